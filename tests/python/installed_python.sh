#!/usr/bin/env bash
# Installs the build to a temporary prefix, moves the prefix, and uses the
# installed package from there with nothing else on PYTHONPATH,
# F111_DATA_DIR unset, and the source and build trees hidden (tmpfs mounts
# in a private mount namespace, where unshare -m is allowed):
#   appendix_e  check_installed.py: trim and Appendix E equal the CLI's
#   example     examples/python/trim_and_fly.py draws its figures
set -euo pipefail
mode="$1"; build_dir="$2"; source_dir="$3"; python="$4"; python_dir="$5"; cli="$6"
source "$(dirname "$0")/../support/cli_helpers.sh"
make_work_dir
install_to_work_prefix "$build_dir"
mv "$work/prefix" "$work/moved"
moved="$work/moved"
cd "$work"
cp "$source_dir/tests/python/check_installed.py" "$source_dir/examples/python/trim_and_fly.py" \
  "$work/"
run_python() {
  local run=(env -u F111_DATA_DIR PYTHONPATH="$moved/$python_dir" MPLBACKEND=Agg "$python" "$@")
  if unshare -m true 2> /dev/null; then
    # The build tree first: it may lie inside the source tree.
    unshare -m bash -c 'mount -t tmpfs tmpfs "$1" && mount -t tmpfs tmpfs "$2" &&
      [ -z "$(ls -A "$2")" ] && shift 2 && exec "$@"' hide "$build_dir" "$source_dir" "${run[@]}"
  else
    echo "note: unshare -m not allowed here: the trees are not hidden"
    "${run[@]}"
  fi
}
case "$mode" in
  appendix_e)
    "$cli" run "$source_dir/data/scenarios/appendix_e.json" --out "$work/cli" > /dev/null
    run_python "$work/check_installed.py" "$moved" "$work/cli/summary.json"
    ;;
  example)
    run_python "$work/trim_and_fly.py" --out "$work/figures"
    test -s "$work/figures/trim_sweep.png"
    test -s "$work/figures/level_turn.png"
    echo "installed example drew trim_sweep.png and level_turn.png"
    ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac
