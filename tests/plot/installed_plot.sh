#!/usr/bin/env bash
# Installs the build to a temporary prefix and plots a run with the installed
# f111sim-plot, from outside the source tree (so only the installed package
# can be found).
set -euo pipefail
build_dir="$1"
run_dir="$2"
source "$(dirname "$0")/../support/cli_helpers.sh"
make_work_dir
install_to_work_prefix "$build_dir"
cd "$work"
env -u PYTHONPATH "$work/prefix/bin/f111sim-plot" "$run_dir" --out "$work/figures" --format png
test -s "$work/figures/$(basename "$run_dir").png"
echo "installed f111sim-plot wrote $(basename "$run_dir").png"
