#!/usr/bin/env bash
# Regenerates the shipped tuned gain schedules (docs/tuning.md): f111sim tune
# on each shipped database with the default grid and options, then the
# schedule copied into data/gains/ and the wind-tunnel figures into
# docs/images/ (tune draws them; without matplotlib it fails: see
# scripts/setup-deps.sh). Deterministic: the same build and data
# give the same files (the figures also need the same matplotlib and
# fonts). About six (wind tunnel) and four (flight test) minutes on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${F111_JOBS:-$(nproc)}"
app=build/bin/f111sim
[ -x "$app" ] || { echo "regenerate-tuned-gains: build first (bash scripts/quickstart.sh)" >&2; exit 2; }
for database in windtunnel flighttest; do
  "$app" tune --database "$database" --jobs "$jobs" --out "build/tune_$database"
  cp "build/tune_$database/tuned_$database.json" data/gains/
done
# The figures docs/tuning.md shows: the wind-tunnel schedule's gains against condition.
for loop in bank velocity altitude alpha climb_angle; do
  cp "build/tune_windtunnel/gains_$loop.png" "docs/images/tuned_gains_$loop.png"
done
git --no-pager diff --stat -- data/gains docs/images || true
