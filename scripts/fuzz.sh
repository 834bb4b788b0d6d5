#!/usr/bin/env bash
# Builds every libFuzzer target of a fuzz build and runs each for SECONDS on its seed corpus.
# A crash leaves its input in BUILD/fuzz-artifacts/ and fails the run; add it to the target's
# corpus and a regression test once fixed.
# usage: scripts/fuzz.sh BUILD_DIR [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1
seconds=${2:-60}
targets=$(sed -n 's/^armature_add_fuzzer(\([A-Za-z0-9_]*\).*/\1/p' Testing/Fuzz/CMakeLists.txt)
cmake --build "$build" -j"$(nproc)" --target $targets
mkdir -p "$build/fuzz-artifacts"
for t in $targets; do
  corpus=$(sed -n "s/^# corpus $t: //p" Testing/Fuzz/CMakeLists.txt)
  dict=Testing/Fuzz/$t.dict
  work="$build/fuzz-corpus/$t"
  mkdir -p "$work"
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
    -artifact_prefix="$build/fuzz-artifacts/$t-")
  [ -f "$dict" ] && args+=(-dict="$dict")
  echo "fuzz: $t for ${seconds}s (corpus: ${corpus:-none})"
  "$build/bin/$t" "${args[@]}" "$work" ${corpus:+Testing/Fuzz/corpus/$corpus} 2>&1 | tail -12
done
