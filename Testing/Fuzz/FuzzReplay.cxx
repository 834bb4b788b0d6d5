// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Replays libFuzzer inputs without libFuzzer: a main() that runs a fuzz target's
// LLVMFuzzerTestOneInput once on every file named on the command line or found (sorted, not
// recursively) in a folder named there. Linked with each fuzz target in builds without
// ARMATURE_BUILD_FUZZERS, so that every build replays the seed corpora and the regression
// inputs as ctests (Armature.Fuzz.<target>.Corpus); a broken invariant aborts, and under
// ARMATURE_ENABLE_SANITIZERS an out-of-bounds access or a leak fails the test.
//   usage: <target>Replay FILE_OR_FOLDER...
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

int main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s FILE_OR_FOLDER...\n", argv[0]);
    return 2;
  }
  if (LLVMFuzzerInitialize)
  {
    LLVMFuzzerInitialize(&argc, &argv);
  }
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i)
  {
    const fs::path arg(argv[i]);
    std::error_code ec;
    if (fs::is_directory(arg, ec))
    {
      std::vector<fs::path> files;
      for (const fs::directory_entry& e : fs::directory_iterator(arg, ec))
      {
        if (e.is_regular_file())
        {
          files.push_back(e.path());
        }
      }
      std::sort(files.begin(), files.end());
      if (files.empty())
      {
        std::fprintf(stderr, "%s: no inputs in %s\n", argv[0], argv[i]);
        return 1;
      }
      inputs.insert(inputs.end(), files.begin(), files.end());
    }
    else if (fs::is_regular_file(arg, ec))
    {
      inputs.push_back(arg);
    }
    else
    {
      std::fprintf(stderr, "%s: cannot read %s\n", argv[0], argv[i]);
      return 1;
    }
  }
  for (const fs::path& p : inputs)
  {
    std::ifstream in(p, std::ios::binary);
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.eof() && in.fail())
    {
      std::fprintf(stderr, "%s: cannot read %s\n", argv[0], p.c_str());
      return 1;
    }
    std::fprintf(stderr, "replay %s (%zu bytes)\n", p.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::fprintf(stderr, "%s: %zu inputs replayed\n", argv[0], inputs.size());
  return 0;
}
