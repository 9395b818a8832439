#!/usr/bin/env bash
# Installs what is missing, builds itplan and plans the river example,
# with pictures of the plan.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
echo "+ build/cli/itplan validate examples/river.yaml"
build/cli/itplan validate examples/river.yaml
echo "+ build/cli/itplan plan examples/river.yaml --out out --graphml --svg --png"
build/cli/itplan plan examples/river.yaml --out out --graphml --svg --png
echo "open out/plan.svg (or out/plan.png) and out/timeline.svg to see the plan"

