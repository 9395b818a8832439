#!/usr/bin/env bash
# Installs what is missing, builds itplan and runs it on the river example.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
echo "+ build/cli/itplan validate examples/river.yaml"
build/cli/itplan validate examples/river.yaml
