#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan, UBSan) and runs them for SECONDS
# together (default 60): a quarter over scenario loading and validation,
# seeded with the examples, an eighth over arrivals files (simulate
# --arrivals), an eighth over requests to the planning service (serve's
# routes, headers and bodies), a quarter over reading plan.json for
# pictures and exports, a quarter over import-map's GeoJSON and ROS map readers. Corpora
# are kept in fuzz-corpus/, fuzz-corpus-arrivals/, fuzz-corpus-service/,
# fuzz-corpus-plan/ and fuzz-corpus-map/ (outside git).
# Exits non-zero on a finding.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
BUILD_TARGETS="fuzz_scenario fuzz_arrivals fuzz_service_request fuzz_plan_picture fuzz_map_import" scripts/build.sh build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_UNITY_BUILD=ON -DITPLAN_BUILD_FUZZ=ON -DITPLAN_BUILD_TESTS=OFF -DITPLAN_BUILD_BENCH=OFF
mkdir -p fuzz-corpus fuzz-corpus-arrivals fuzz-corpus-service fuzz-corpus-plan fuzz-corpus-map build-fuzz/findings
run() {
  local target=$1 time=$2
  shift 2
  build-fuzz/tests/fuzz/"$target" -max_total_time="$time" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 "$@" >"build-fuzz/$target.log" 2>&1 || true
  grep -E 'stat::number_of_executed_units|Done|ERROR|SUMMARY|==[0-9]+==' "build-fuzz/$target.log" || true
  # A finding's own report (the exception, the stack), which the summary above leaves out.
  if grep -q -E '^==[0-9]+== ?ERROR' "build-fuzz/$target.log"; then
    grep -v -E '^#[0-9]+|^INFO:|^\s*$' "build-fuzz/$target.log" | tail -60 >&2
  fi
}
run fuzz_scenario $((seconds / 4)) -max_len=4096 -dict=tests/fuzz/scenario.dict fuzz-corpus examples tests/fuzz/seeds
run fuzz_arrivals $((seconds / 8)) -max_len=4096 fuzz-corpus-arrivals tests/fuzz/arrivals-seeds
run fuzz_service_request $((seconds / 8)) -max_len=8192 fuzz-corpus-service tests/fuzz/service-seeds
run fuzz_plan_picture $((seconds / 4)) -max_len=16384 fuzz-corpus-plan tests/fuzz/plan-seeds
run fuzz_map_import $((seconds - seconds / 2 - seconds / 4)) -max_len=4096 fuzz-corpus-map tests/fuzz/map-seeds
# libFuzzer leaves crash-*, leak-*, timeout-* or oom-* files when it finds something.
if compgen -G "build-fuzz/findings/*" >/dev/null; then
  echo "fuzz: findings in build-fuzz/findings/:" >&2
  ls build-fuzz/findings >&2
  for f in build-fuzz/findings/*; do
    echo "--- $f, base64:" >&2
    base64 -w 0 "$f" | head -c 12000 >&2
    echo >&2
  done
  exit 1
fi
