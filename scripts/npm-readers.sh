#!/usr/bin/env bash
# Installs the readers the MCAP export's tests decode with (the MCAP
# reference reader and Foxglove's ROS 2 CDR deserialiser, from the npm
# registry) into tests/export/npm/node_modules, exactly as its
# package-lock.json pins them; nothing when they are there already.
set -euo pipefail
cd "$(dirname "$0")/../tests/export/npm"
stamp=node_modules/.itplan-lock
if [[ -f $stamp ]] && cmp -s package-lock.json "$stamp"; then exit 0; fi
if ! command -v npm >/dev/null; then
  echo "npm-readers: npm is missing (scripts/install-deps.sh installs it); the MCAP tests are skipped" >&2
  exit 0
fi
echo "npm-readers: installing the MCAP readers (npm ci)" >&2
npm ci --no-audit --no-fund --loglevel=error >/dev/null
cp package-lock.json "$stamp"
