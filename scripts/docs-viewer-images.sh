#!/usr/bin/env bash
# Redraws the pictures of the README and docs/ of two payloads at once (after a build): the
# harbour example's plan and timeline, and a still of its viewer at 35 s taken
# by headless Chromium; and the ferry channel's viewer at 33 s, as the ferry
# turns in the basin.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
build/cli/itplan plan examples/harbour.yaml --out "$out" --svg --html --no-roadmap >/dev/null
cp "$out/plan.svg" docs/images/harbour-plan.svg
cp "$out/timeline.svg" docs/images/harbour-timeline.svg
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1400,900 \
  --virtual-time-budget=5000 --screenshot="$out/viewer.png" "file://$out/plan.html#t=35" >/dev/null 2>&1
cp "$out/viewer.png" docs/images/viewer.png
build/cli/itplan plan examples/ferry-channel.yaml --out "$out/ferry" --html --no-roadmap >/dev/null
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1400,900 \
  --virtual-time-budget=5000 --screenshot="$out/ferry.png" "file://$out/ferry/plan.html#t=33" >/dev/null 2>&1
cp "$out/ferry.png" docs/images/ferry-channel-viewer.png
rm -rf "$out"
echo "wrote docs/images/harbour-plan.svg, harbour-timeline.svg, viewer.png, ferry-channel-viewer.png"
