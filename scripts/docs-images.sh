#!/usr/bin/env bash
# Redraws the README's pictures from the river example (after a build).
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
build/cli/itplan plan examples/river.yaml --out "$out" --svg --no-roadmap >/dev/null
cp "$out/plan.svg" docs/images/river-plan.svg
cp "$out/timeline.svg" docs/images/river-timeline.svg
rm -rf "$out"
echo "wrote docs/images/river-plan.svg, docs/images/river-timeline.svg"
