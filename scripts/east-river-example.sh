#!/usr/bin/env bash
# Rebuilds examples/east-river.yaml: the world imported from the NYC borough
# boundaries (python3-geopandas ships them), then the fleet, the pier template
# and the tasks below. The IMPORT line is what tests/io/check_nyc_map.py re-runs
# to check that the shipped world is the one the zip gives.
set -euo pipefail
cd "$(dirname "$0")/.."
zip=${1:-/usr/lib/python3/dist-packages/geopandas/datasets/nybb_16a.zip}
IMPORT="import-map /vsizip/NYBB --bbox 985000 195000 1000000 210000 --simplify 2 --name east-river"
out=$(mktemp --suffix=.yaml)
build/cli/itplan ${IMPORT/NYBB/$zip} --out "$out" >/dev/null
{
  cat <<HEADER
# The East River between Manhattan (west), Brooklyn (south-east) and Queens
# (north-east), 4.6 km square, from the NYC Department of City Planning's
# borough boundaries (nybb_16a, NAD83 / New York Long Island, US feet), which
# are public domain ("freely available to all New York City agencies and the
# public", nybb_metadata.pdf; Debian's python3-geopandas ships the zip).
# Made by scripts/east-river-example.sh with
#   itplan ${IMPORT}
# (NYBB: the zip's path), then the sections after the world added by hand.
HEADER
  cat "$out"
  cat <<'FLEET'

agent_types:
  truck:
    terrain: [land]
    footprint: {box: [10, 4]}
    speed: 10
    angular_speed: 0.5
  ferry:
    terrain: [water]
    footprint: {box: [30, 10]}
    speed: 8
    angular_speed: 0.2

robots:
  - {name: manhattan_truck, type: truck, start: [900, 2600, 0]}
  - {name: brooklyn_truck, type: truck, start: [3600, 1300, 1.5708]}
  - {name: queens_truck, type: truck, start: [3900, 3500, 3.14159]}
  - {name: ferry1, type: ferry, start: [2300, 3600, -1.5708]}
  - {name: ferry2, type: ferry, start: [2000, 900, 0.5]}

templates:
  pier:                         # a truck backs onto the quay, a ferry comes alongside
    handoff_cost: 60
    participants:
      - {type: truck, start: [-40, 0, 0], goal: [-6, 0, 0]}
      - {type: ferry, start: [60, 0, 3.14159], goal: [16, 0, 3.14159]}

placements:                     # itplan place (or plan) finds the piers along the shore
  - {template: pier, auto: {count: 3, between: [land, water]}}

tasks:
  - {name: produce, start: [700, 2200], goal: [3700, 1000], radius: 5}
  - {name: parcels, start: [1200, 3200], goal: [4100, 3300], radius: 5}
  - {name: tools, start: [3500, 800], goal: [4400, 3400], radius: 5}

planner:
  samples: 600
  k: 10
  template_samples: 60
  resolution: 1.0
FLEET
} >examples/east-river.yaml
rm -f "$out"
echo "wrote examples/east-river.yaml"
