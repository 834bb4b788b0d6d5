// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// What the `armature` command-line tests share: running the tool as a user would (through the
// shell, optionally with a changed environment) and reading its exit code and both streams.
#ifndef ArmatureCLITestUtilities_h
#define ArmatureCLITestUtilities_h

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace armature_cli_test
{

struct Result
{
  int Code = -1;  ///< the exit status; -1 when the tool died of a signal
  int Signal = 0; ///< the signal that ended it (SIGABRT: 6), 0 when it exited
  std::string Out, Err;
};

inline std::string Slurp(const std::string& path)
{
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Runs `environment exe args` through the shell (`environment`: e.g. "env -u DISPLAY"), with
/// stdout and stderr captured in files under `dir`.
inline Result Run(const std::string& exe,
  const std::string& dir,
  const std::string& args,
  const std::string& environment = std::string())
{
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  const std::string cmd = environment + (environment.empty() ? "" : " ") + "\"" + exe + "\" " +
    args + " > \"" + out + "\" 2> \"" + err + "\"";
  const int status = std::system(cmd.c_str());
  Result r;
  if (WIFEXITED(status))
  {
    r.Code = WEXITSTATUS(status);
  }
  else if (WIFSIGNALED(status))
  {
    r.Signal = WTERMSIG(status);
  }
  r.Out = Slurp(out);
  r.Err = Slurp(err);
  return r;
}

inline bool Contains(const std::string& text, const std::string& what)
{
  if (text.find(what) == std::string::npos)
  {
    std::cerr << "expected to find '" << what << "' in:\n" << text << "\n";
    return false;
  }
  return true;
}

inline bool Lacks(const std::string& text, const std::string& what)
{
  if (text.find(what) != std::string::npos)
  {
    std::cerr << "did not expect '" << what << "' in:\n" << text << "\n";
    return false;
  }
  return true;
}

} // namespace armature_cli_test

#endif
