#!/usr/bin/env bash
# Installs the built library to a temporary prefix, then configures, builds
# and runs examples/consumer against it with find_package(f111sim).
set -euo pipefail
build_dir="$1"
source_dir="$2"
source "$(dirname "$0")/../support/cli_helpers.sh"
make_work_dir
install_to_work_prefix "$build_dir"
cmake -S "$source_dir/examples/consumer" -B "$work/consumer" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
"$work/consumer/consumer"
