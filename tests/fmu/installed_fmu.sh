#!/usr/bin/env bash
# Installs the build to a temporary prefix, MOVES the prefix, and imports
# the installed share/f111sim/fmu/f111sim.fmu with the test importer
# (check_fmu.py over fmi_importer.py), comparing against the installed
# Python package f111sim; F111_DATA_DIR unset, and the source and build
# trees hidden (tmpfs mounts in a private mount namespace) where unshare -m
# is allowed, so that the FMU can only read what its archive holds.
#   installed_fmu.sh <build dir> <source dir> <python> <python dir in the prefix>
set -euo pipefail
build_dir="$1"; source_dir="$2"; python="$3"; python_dir="$4"
source "$(dirname "$0")/../support/cli_helpers.sh"
make_work_dir
install_to_work_prefix "$build_dir"
mv "$work/prefix" "$work/moved"
moved="$work/moved"
fmu="$moved/share/f111sim/fmu/f111sim.fmu"
[ -f "$fmu" ] || { echo "FAILED: the install has no $fmu"; exit 1; }
cp "$source_dir/tests/fmu/check_fmu.py" "$source_dir/tests/fmu/fmi_importer.py" "$work/"
cd "$work"
run=(env -u F111_DATA_DIR PYTHONPATH="$moved/$python_dir" "$python" "$work/check_fmu.py" "$fmu"
  "$work")
if unshare -m true 2> /dev/null; then
  # The build tree first: it may lie inside the source tree.
  unshare -m bash -c 'mount -t tmpfs tmpfs "$1" && mount -t tmpfs tmpfs "$2" &&
    [ -z "$(ls -A "$2")" ] && shift 2 && exec "$@"' hide "$build_dir" "$source_dir" "${run[@]}"
else
  echo "note: unshare -m not allowed here: the trees are not hidden"
  "${run[@]}"
fi
# The binary needs nothing outside the archive but the C/C++ runtime.
binary="$work/unpacked/binaries/linux64/f111sim.so"
needed="$(readelf -d "$binary" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
echo "f111sim.so needs: $(echo $needed)"
for library in $needed; do
  case "$library" in
    libc.so.* | libm.so.* | libstdc++.so.* | libgcc_s.so.* | ld-linux*.so.* | libpthread.so.* | libdl.so.*) ;;
    *) [ -f "$work/unpacked/binaries/linux64/$library" ] ||
      { echo "FAILED: f111sim.so needs $library, which is neither the C/C++ runtime nor in the FMU"; exit 1; } ;;
  esac
done
runpath="$(readelf -d "$binary" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')"
[ "$runpath" = '$ORIGIN' ] || { echo "FAILED: f111sim.so's RUNPATH is '$runpath', not \$ORIGIN alone"; exit 1; }
exported="$(nm -D --defined-only "$binary" | awk '{print $3}' | grep -v '^fmi2' || true)"
[ -z "$exported" ] || { echo "FAILED: f111sim.so exports more than fmi2*: $exported"; exit 1; }
echo "f111sim.so is self-contained and exports only the fmi2 functions"
