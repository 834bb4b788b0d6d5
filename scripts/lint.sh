#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Static checks on the project's own sources: clang-tidy (checks in .clang-tidy) and cppcheck.
# usage: scripts/lint.sh BUILD_DIR   (a configured build with compile_commands.json)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ -f "$build/compile_commands.json" ] || {
  echo "lint: $build/compile_commands.json missing (configure with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)" >&2
  exit 2
}
mapfile -t sources < <(git ls-files 'Filters/*.cxx' 'Rendering/*.cxx' 'Examples/*.cxx' 'Tools/*.cxx' | grep -v '/Testing/')

echo "lint: clang-tidy on ${#sources[@]} files"
tidy=$(command -v clang-tidy-14 || command -v clang-tidy)
printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -n 4 "$tidy" -p "$build" --quiet \
  > "$build/clang-tidy.log" 2>&1 || true
grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated|^Suppressed|^Use -header-filter|^Use -system-headers' \
  "$build/clang-tidy.log" || true
if grep -q -E 'error:|warning:' "$build/clang-tidy.log"; then
  echo "lint: clang-tidy found problems" >&2
  exit 1
fi

echo "lint: cppcheck"
cppcheck --quiet --error-exitcode=1 --std=c++17 --language=c++ \
  --enable=warning,performance,portability \
  --inline-suppr --suppress=missingIncludeSystem --suppress=unknownMacro \
  --suppress='*:/usr/*' \
  -I Filters/Core -I Filters -I Rendering \
  -D__linux__ -DVTKARMATUREFILTERS_EXPORT= -DVTKARMATURERENDERING_EXPORT= \
  "${sources[@]}"
echo "lint: clean"
