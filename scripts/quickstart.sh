#!/usr/bin/env bash
# Installs the dependencies, builds f111sim, runs the main job on the
# default scenario and draws its report-style figure (docs/plots.md). The
# README's first quick-start command.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup-deps.sh
jobs="${F111_JOBS:-$(nproc)}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs" --target f111sim_app _f111sim   # the CLI and the Python module

# The default scenario is the report's Appendix E flight: trim at
# 30 000 kg, 26 deg sweep, Mach 0.7, 400 ft on the wind-tunnel database,
# then a 3 g right turn and a 2000 ft climb with a 2 g left turn.
build/bin/f111sim run data/scenarios/appendix_e.json --out out/appendix_e

# The run as the report draws its Figures 13-27: controls and response,
# references with the response overlaid, the ground track.
/usr/bin/python3 scripts/f111sim-plot out/appendix_e --format png
echo "Figure: $(pwd)/out/appendix_e/appendix_e.png"
