#!/usr/bin/env bash
# Builds f111sim with warnings as errors and runs the whole test suite
# through ctest. This is the README's second quick-start command, and what
# CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup-deps.sh
jobs="${F111_JOBS:-$(nproc)}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DF111_WERROR=ON
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"
