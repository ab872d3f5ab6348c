#!/usr/bin/env bash
# Installs the build to a temporary prefix, MOVES the prefix, then - with the
# source and build trees out of reach - builds every CMake project in
# examples/ against the moved prefix and runs it, runs the installed app,
# checks that no installed file names either tree, that a binary outside any
# prefix falls back to the built-in database (and that a bad F111_DATA_DIR is
# an error), and builds one-file consumers with pkg-config. Any failing step fails the test (set -e,
# and every program's exit status is checked).
#   install_examples.sh <build dir> <source dir>
# The trees are hidden with `unshare -m` and a tmpfs mounted over each (needs
# root or user namespaces); where that is not possible the programs run under
# `strace -f -e trace=file` and any path opened under either tree fails the
# test. With neither available the test is skipped (exit 77).
set -euo pipefail
build_dir="$(cd "$1" && pwd -P)"
source_dir="$(cd "$2" && pwd -P)"
here="$(cd "$(dirname "$0")" && pwd -P)"

work="$(mktemp -d "${TMPDIR:-/tmp}/f111sim-install.XXXXXX")"
trap 'rm -rf "$work"' EXIT
case "$work/" in
  "$source_dir/"* | "$build_dir/"*) echo "the work folder $work is inside a tree to hide"; exit 1 ;;
esac

cmake --install "$build_dir" --prefix "$work/staging" > "$work/install.log"
mv "$work/staging" "$work/prefix"
echo "installed to $work/staging, moved to $work/prefix"

# Everything the hidden run needs is copied out of the trees first.
cp -r "$source_dir/examples" "$work/examples"
cp "$here/run_installed.sh" "$here/pkgconfig_consumer.cc" "$here/check_installed_docs.sh" \
  "$here/check_no_tree_paths.py" "$work/"

# F111_INSTALL_TEST_HIDE=strace forces the fallback (to test it where
# unshare works).
hide="${F111_INSTALL_TEST_HIDE:-auto}"
if [ "$hide" != strace ] && unshare -m true 2> /dev/null; then
  echo "hiding $source_dir and $build_dir with unshare -m and tmpfs mounts"
  unshare -m bash -c '
    set -e
    mount -t tmpfs tmpfs "$2"
    [ -d "$1" ] && mount -t tmpfs tmpfs "$1"
    exec bash "$3/run_installed.sh" "$3" "$1" "$2" hidden' \
    hide "$build_dir" "$source_dir" "$work"
elif command -v strace > /dev/null; then
  echo "checking opened paths with strace (unshare -m not possible here, or F111_INSTALL_TEST_HIDE=strace)"
  bash "$work/run_installed.sh" "$work" "$build_dir" "$source_dir" strace
else
  echo "SKIPPED: neither unshare -m nor strace is available to keep the trees out of reach"
  exit 77
fi
