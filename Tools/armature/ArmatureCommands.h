// SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
// SPDX-License-Identifier: BSD-3-Clause
// Subcommands of the `armature` command-line tool. Each takes the arguments after its name
// and returns the process exit code (0 success, 1 bad input or failure, 2 usage error).
#ifndef ArmatureCommands_h
#define ArmatureCommands_h

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace armature
{
namespace cli
{

/// Parsed command line: positional arguments and --options (with or without values).
struct Arguments
{
  std::vector<std::string> Positional;
  std::map<std::string, std::string> Options; ///< the last value of each option
  /// Every value option with its value, in command-line order (for repeatable options).
  std::vector<std::pair<std::string, std::string>> Sequence;
  bool Help = false; ///< -h or --help: the command prints its usage on stdout and exits 0

  /// valueOptions: the options that take a value (e.g. "-o", "--time"); the others are flags.
  /// Returns "" or a usage error.
  std::string Parse(int argc,
    char** argv,
    const std::vector<std::string>& valueOptions,
    const std::vector<std::string>& flags);
  bool Has(const std::string& option) const { return this->Options.count(option) > 0; }
  /// `alias` is another spelling of `canonical` (`ik --skeleton-out` for its `-o`): its value
  /// moves there. Returns "" or a usage error when both are given.
  std::string Alias(const std::string& alias, const std::string& canonical);
  std::string Get(const std::string& option, const std::string& fallback = "") const;
  /// Parses a finite number; returns false with a message on error.
  bool GetNumber(const std::string& option, double& value, std::string& error) const;
};

int Info(int argc, char** argv);
int Skin(int argc, char** argv);
/// `render [FILE...] -o OUT.png`: off-screen pictures, frames and movies (ArmatureRender.cxx).
int Render(int argc, char** argv);
/// `pose FILE ...`: dispatches by the input's extension (ArmaturePose.cxx).
int Pose(int argc, char** argv);
/// `ik SKELETON.vtp|CHARACTER.gltf ...`: CCD, FABRIK or two-bone IK (ArmatureIK.cxx).
int IK(int argc, char** argv);

/// `convert IN OUT`: one format into another (.gltf, .glb, .bvh, .vtp, .vtm; ArmatureConvert.cxx).
int Convert(int argc, char** argv);
/// `retarget MOTION CHARACTER -o OUT`: a take drives a character (ArmatureRetarget.cxx).
int Retarget(int argc, char** argv);
/// Prints "armature <command>: error: message" to stderr; returns 1 (bad input, runtime error).
int Fail(const std::string& command, const std::string& message);

/// Prints "usage: armature <usage>" and, when `error` is not empty, "armature <command>: error:
/// <error>" to stderr; returns 2 (a usage error: what the command line alone shows is wrong).
int UsageError(const std::string& command, const std::string& usage, const std::string& error);

/// Prints "usage: armature <usage>" to stdout; returns 0 (the answer to -h and --help).
int PrintUsage(const std::string& usage);

/// Prints "armature <command>: warning: message" to stderr.
void Warn(const std::string& command, const std::string& message);

} // namespace cli
} // namespace armature

#endif
