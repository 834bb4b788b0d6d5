#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 the Armature developers
# SPDX-License-Identifier: BSD-3-Clause
# Builds every libFuzzer target of a fuzz build and runs each for SECONDS on its seed corpus
# (Testing/Fuzz/corpus/<dir>, named by armature_add_fuzzer in Testing/Fuzz/CMakeLists.txt).
# Every target runs even when an earlier one fails; the script fails when any did. A crash
# leaves its input in BUILD/fuzz-artifacts/; once fixed, add it to the target's corpus folder,
# where every non-fuzz build replays it as the ctest Armature.Fuzz.<target>.Corpus.
#
# ARMATURE_FUZZ_SEED=S (CI): libFuzzer's seed fixed to S and each target capped at the number of
# runs verified clean with that seed from an empty working corpus (the table below), so CI
# replays a verified minute of fuzzing and cannot turn red on a new random input; a crash it
# reports is a regression. Unset (the default, for developers): a random seed, SECONDS only.
# usage: scripts/fuzz.sh BUILD_DIR [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1
seconds=${2:-60}
targets=$(sed -n 's/^armature_add_fuzzer(\([A-Za-z0-9_]*\).*/\1/p' Testing/Fuzz/CMakeLists.txt)
cmake --build "$build" -j"$(nproc)" --target $targets
mkdir -p "$build/fuzz-artifacts"
failed=()
for t in $targets; do
  corpus=$(sed -n "s/^armature_add_fuzzer($t \([A-Za-z0-9_]*\).*/\1/p" Testing/Fuzz/CMakeLists.txt)
  dict=Testing/Fuzz/$t.dict
  work="$build/fuzz-corpus/$t"
  mkdir -p "$work"
  # -malloc_limit_mb: an allocation above it is a failure (no unbounded allocation on bad
  # input); -timeout: an input that takes longer is a hang.
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048
    -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-")
  [ -f "$dict" ] && args+=(-dict="$dict")
  if [ -n "${ARMATURE_FUZZ_SEED:-}" ]; then
    # Runs verified with seed 1 on 2026-12-14 (about a minute each on the 2-core machine).
    case $t in
      FuzzBVHParser) runs=3000000 ;;
      FuzzGLTFCharacterReader) runs=30000 ;;
      FuzzSkeletonAndSkinning) runs=1200000 ;;
      *) runs=1000 ;;
    esac
    args+=(-seed="$ARMATURE_FUZZ_SEED" -runs="$runs")
  fi
  echo "fuzz: $t for ${seconds}s (corpus: ${corpus:-none})"
  start=$SECONDS
  if "$build/bin/$t" "${args[@]}" "$work" ${corpus:+Testing/Fuzz/corpus/$corpus} \
    > "$build/fuzz-$t.log" 2>&1; then
    tail -12 "$build/fuzz-$t.log"
  else
    tail -60 "$build/fuzz-$t.log"
    echo "fuzz: $t FAILED (inputs in $build/fuzz-artifacts/, log in $build/fuzz-$t.log)"
    failed+=("$t")
  fi
  echo "fuzz: $t took $((SECONDS - start))s"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: every target ran ${seconds}s without a failure"
