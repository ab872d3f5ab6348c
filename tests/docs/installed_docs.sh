#!/usr/bin/env bash
# Installs the build to a temporary prefix, moves the prefix, and checks the
# documentation it carries (tests/install/check_installed_docs.sh).
#   installed_docs.sh <build dir> <source dir>
set -euo pipefail
source "$2/tests/support/cli_helpers.sh"
make_work_dir
install_to_work_prefix "$1"
grep -q "Pointed the \$schema of" "$work/install.log" || { cat "$work/install.log"; exit 1; }
mv "$work/prefix" "$work/moved"
bash "$2/tests/install/check_installed_docs.sh" "$work/moved"
