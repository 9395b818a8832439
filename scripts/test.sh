#!/usr/bin/env bash
# Installs what is missing, builds and runs the whole test suite: a release
# build, the same suite under AddressSanitizer and UndefinedBehaviorSanitizer,
# and the fuzzers (scenarios, arrivals, service requests, plan.json, maps) for about a minute (FUZZ_SECONDS to change it).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
scripts/install-deps.sh
scripts/npm-readers.sh

step() { printf '\n== %s (%ds)\n' "$1" $((SECONDS - start)); }

step "release build and tests"
scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
ctest --test-dir build --output-on-failure -j"$(nproc)"

step "sanitizer build and tests (ASan + UBSan)"
# -O1 with line tables only: what ASan's own documentation advises, enough
# for symbolised stacks, and half the compile time of -O2 -g on a cold cache.
# A unity build (eight sources a unit: the heavy headers parsed once for
# them) halves it again; the release build above stays one unit a source,
# so that every file still compiles on its own.
scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DITPLAN_SANITIZE=ON -DITPLAN_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON
# Left to the release suite: the same code on a real map of kilometres
# (the East River's placement, viewer and bag, the NYC import: the harbour
# and river run the same paths here) and the installed-package consumer.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp ctest --test-dir build-asan --output-on-failure -j"$(nproc)" \
  -E 'east-river|EastRiver|map_import_nyc|install\.find_package_consumer'

step "fuzzing the scenario loader, the arrivals reader, the service, the plan reader and the map importer"
scripts/fuzz.sh "${FUZZ_SECONDS:-60}"

step "all passed"
