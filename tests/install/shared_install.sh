#!/usr/bin/env bash
# The shared-library form, from nothing of the main build: configures and
# builds a BUILD_SHARED_LIBS=ON tree of the libraries, the app, the C API and
# the FMU in a temporary folder, installs it, MOVES the prefix and DELETES
# its data folder, then - with the source tree and both build trees out of
# reach - runs shared_run.sh there (SONAMEs and RUNPATHs, no tree path in
# any installed file, a core-only consumer with fmt's and nlohmann_json's
# packages hidden trimming on the built-in database, the component errors,
# the app without data).
#   shared_install.sh <source dir> <main build dir> [compiler launcher]
# The trees are hidden as in install_examples.sh (unshare -m and tmpfs
# mounts, else strace); with neither the test is skipped (exit 77).
set -euo pipefail
source_dir="$(cd "$1" && pwd -P)"
main_build="$(cd "$2" && pwd -P)"
launcher="${3:-}"
here="$(cd "$(dirname "$0")" && pwd -P)"

work="$(mktemp -d "${TMPDIR:-/tmp}/f111sim-shared.XXXXXX")"
trap 'rm -rf "$work"' EXIT
case "$work/" in
  "$source_dir/"* | "$main_build/"*) echo "the work folder $work is inside a tree to hide"; exit 1 ;;
esac
shared_build="$work/build-shared"

started=$SECONDS
launcher_option=()
[ -n "$launcher" ] && launcher_option=("-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher")
cmake -S "$source_dir" -B "$shared_build" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON \
  -DF111_WERROR=ON -DF111_BUILD_TESTS=OFF -DF111_BUILD_BENCHMARKS=OFF -DF111_BUILD_PYTHON=OFF \
  "${launcher_option[@]}" > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$shared_build" -j "${F111_JOBS:-$(nproc)}" --target f111sim_core f111sim f111sim_tune \
  f111sim_app f111sim_manpage f111sim_c f111sim_c_static f111sim_fmu_archive > "$work/build.log" 2>&1 ||
  { tail -50 "$work/build.log"; exit 1; }
echo "shared tree configured and built in $((SECONDS - started)) s"

cmake --install "$shared_build" --prefix "$work/staging" > "$work/install.log"
mv "$work/staging" "$work/prefix"
rm -rf "$work/prefix/share/f111sim"
echo "installed to $work/staging, moved to $work/prefix, share/f111sim deleted"

mkdir -p "$work/examples"
cp -r "$source_dir/examples/builtin_database" "$source_dir/examples/consumer" "$work/examples/"
cp "$here/shared_run.sh" "$here/check_no_tree_paths.py" "$work/"

hide="${F111_INSTALL_TEST_HIDE:-auto}"
if [ "$hide" != strace ] && unshare -m true 2> /dev/null; then
  echo "hiding $source_dir, $main_build and $shared_build with unshare -m and tmpfs mounts"
  unshare -m bash -c '
    set -e
    for tree in "$2" "$3" "$4"; do [ -d "$tree" ] && mount -t tmpfs tmpfs "$tree"; done
    exec bash "$1/shared_run.sh" "$1" "$2" "$3" "$4" hidden' \
    hide "$work" "$source_dir" "$main_build" "$shared_build"
elif command -v strace > /dev/null; then
  echo "checking opened paths with strace (unshare -m not possible here, or F111_INSTALL_TEST_HIDE=strace)"
  bash "$work/shared_run.sh" "$work" "$source_dir" "$main_build" "$shared_build" strace
else
  echo "SKIPPED: neither unshare -m nor strace is available to keep the trees out of reach"
  exit 77
fi
