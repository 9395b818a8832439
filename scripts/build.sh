#!/usr/bin/env bash
# Configures (once) and builds one build folder: every target, or only those
# named in BUILD_TARGETS (space-separated).
# Usage: scripts/build.sh DIR [cmake options for the first configure...]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=$1
shift
# ccache lives outside the clone so that a fresh clone reuses earlier builds.
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
export CCACHE_BASEDIR=$PWD
export CCACHE_NOHASHDIR=1
if [[ ! -f "$dir/build.ninja" ]]; then
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
fi
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
