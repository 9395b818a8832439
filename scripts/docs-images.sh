#!/usr/bin/env bash
# Redraws the pictures of the README and docs/ (after a build): the river example's plan and
# timeline, the turning boat's plan, the East River's plan, and the paper's figures 3 to 5 from bench/paper_experiments.py
# (whose table, with the harbour and tutorial rows, goes to docs/images/paper-table.md),
# and the performance plots of bench/performance_plots.py.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
build/cli/itplan plan examples/river.yaml --out "$out" --svg --no-roadmap >/dev/null
cp "$out/plan.svg" docs/images/river-plan.svg
cp "$out/timeline.svg" docs/images/river-timeline.svg
build/cli/itplan plan examples/river-turning.yaml --out "$out/river-turning" --svg --no-roadmap >/dev/null
cp "$out/river-turning/plan.svg" docs/images/river-turning-plan.svg
build/cli/itplan plan examples/east-river.yaml --out "$out/east-river" --svg --no-roadmap >/dev/null
cp "$out/east-river/plan.svg" docs/images/east-river-plan.svg
scripts/docs-viewer-images.sh
bench/paper_experiments.py --out "$out/paper" --beyond >/dev/null
cp "$out"/paper/fig3-river.svg "$out"/paper/fig4-field.svg "$out"/paper/fig5-lake.svg docs/images/
cp "$out/paper/table.md" docs/images/paper-table.md
# Performance plots: the OMPL comparison only where OMPL was found (install-deps.sh installs it).
bench/performance_plots.py --build build --out "$out/performance" >/dev/null
cp "$out"/performance/perf-*.svg docs/images/
rm -rf "$out"
echo "wrote docs/images/river-plan.svg, river-timeline.svg, river-turning-plan.svg, east-river-plan.svg, harbour-*.svg, viewer.png, fig3-river.svg, fig4-field.svg, fig5-lake.svg, paper-table.md, perf-*.svg"
