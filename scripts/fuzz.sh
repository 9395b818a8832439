#!/usr/bin/env bash
# Builds the libFuzzer target over scenario loading and validation (clang,
# ASan, UBSan) and runs it for SECONDS (default 60), seeded with the examples
# and the corpus kept in fuzz-corpus/ (outside git). Exits non-zero on a finding.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
BUILD_TARGETS=fuzz_scenario scripts/build.sh build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DITPLAN_BUILD_FUZZ=ON -DITPLAN_BUILD_TESTS=OFF -DITPLAN_BUILD_BENCH=OFF
corpus=fuzz-corpus
mkdir -p "$corpus" build-fuzz/findings
build-fuzz/tests/fuzz/fuzz_scenario -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -dict=tests/fuzz/scenario.dict -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 \
  "$corpus" examples tests/fuzz/seeds 2>&1 | grep -E 'stat::number_of_executed_units|Done|ERROR|SUMMARY|==[0-9]+==' || true
# libFuzzer leaves crash-*, leak-*, timeout-* or oom-* files when it finds something.
if compgen -G "build-fuzz/findings/*" >/dev/null; then
  echo "fuzz: findings in build-fuzz/findings/:" >&2
  ls build-fuzz/findings >&2
  exit 1
fi
