#!/usr/bin/env bash
# Configures (once) and builds one build folder.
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
cmake --build "$dir" -j"$(nproc)"
