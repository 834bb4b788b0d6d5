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

# Formatting (.clang-format, clang-format 14) of every C++ file, tests included, and a licence
# line in every source file: both cheap, so they run first.
format=$(command -v clang-format-14 || command -v clang-format)
mapfile -t cxx < <(git ls-files '*.h' '*.cxx')
echo "lint: clang-format on ${#cxx[@]} files"
if ! "$format" --style=file --dry-run -Werror "${cxx[@]}" > "$build/clang-format.log" 2>&1; then
  head -40 "$build/clang-format.log" >&2
  echo "lint: unformatted files (fix: git ls-files '*.h' '*.cxx' | xargs $format -i)" >&2
  exit 1
fi
mapfile -t unlicensed < <(git ls-files '*.h' '*.cxx' '*.py' '*.cmake' '*.sh' '*CMakeLists.txt' \
  '*.in' .ci/run | grep -v '^Testing/Fuzz/corpus/' | xargs grep -L 'SPDX-License-Identifier: BSD-3-Clause')
if [ ${#unlicensed[@]} -gt 0 ]; then
  printf 'lint: no SPDX-License-Identifier line: %s\n' "${unlicensed[@]}" >&2
  exit 1
fi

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
