// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
#include "ArmatureFileIO.h"

#include "vtksys/SystemTools.hxx"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace armature
{
namespace vtk
{

const char* const TemporarySuffix = ".armature-tmp";

namespace
{

std::string WriteOne(const std::string& path, const FileProducer& produce)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    return "cannot create '" + path + "': " + std::strerror(errno);
  }
  std::string e = produce(out);
  if (!e.empty())
  {
    return e;
  }
  out.close();
  if (!out)
  {
    return "cannot write '" + path + "' (disk full?)";
  }
  return std::string();
}

} // namespace

std::string WriteFilesReplacing(const std::vector<std::pair<std::string, FilePieces>>& files)
{
  std::vector<std::pair<std::string, FileProducer>> producers;
  for (const auto& f : files)
  {
    const FilePieces* pieces = &f.second;
    producers.emplace_back(f.first,
      [pieces](std::ostream& out)
      {
        for (const auto& p : *pieces)
        {
          out.write(p.first, static_cast<std::streamsize>(p.second));
        }
        return std::string();
      });
  }
  return WriteFilesStreaming(producers);
}

std::string WriteFilesStreaming(const std::vector<std::pair<std::string, FileProducer>>& files)
{
  for (const auto& f : files)
  {
    std::string folder = vtksys::SystemTools::GetFilenamePath(f.first);
    if (folder.empty())
    {
      folder = ".";
    }
    if (!vtksys::SystemTools::FileIsDirectory(folder))
    {
      return "the folder of '" + f.first + "' does not exist";
    }
  }
  std::vector<std::string> temps;
  const auto removeTemps = [&temps]()
  {
    for (const std::string& t : temps)
    {
      std::remove(t.c_str());
    }
  };
  for (const auto& f : files)
  {
    temps.push_back(f.first + TemporarySuffix);
    std::string e = WriteOne(temps.back(), f.second);
    if (!e.empty())
    {
      removeTemps();
      return e;
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    if (std::rename(temps[i].c_str(), files[i].first.c_str()) != 0)
    {
      const std::string reason = std::strerror(errno);
      removeTemps();
      return "cannot replace '" + files[i].first + "': " + reason;
    }
  }
  return std::string();
}

} // namespace vtk
} // namespace armature
