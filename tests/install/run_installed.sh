#!/usr/bin/env bash
# The part of install_examples.sh that runs with the source and build trees
# out of reach (see there).
#   run_installed.sh <work> <build dir> <source dir> hidden|strace
set -euo pipefail
work="$1"; build_dir="$2"; source_dir="$3"; mode="$4"
prefix="$work/prefix"
unset F111_DATA_DIR

fail() { echo "FAILED: $*"; exit 1; }

# The working folder may lie in a hidden tree; Debian's python3 (a pyenv shim
# on PATH would look for its settings there).
cd "$work"
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3

if [ "$mode" = hidden ]; then
  [ -z "$(ls -A "$source_dir")" ] || fail "$source_dir is still visible"
  [ ! -d "$build_dir" ] || [ -z "$(ls -A "$build_dir")" ] || fail "$build_dir is still visible"
fi

# Runs a program; in strace mode fails if it opened anything under a tree.
run() {
  local log="$work/run.log" status=0
  if [ "$mode" = strace ]; then
    strace -f -qq -e trace=file -o "$work/strace.log" "$@" > "$log" 2>&1 || status=$?
    if grep -E "\"($source_dir|$build_dir)(/|\")" "$work/strace.log"; then
      cat "$log"; fail "$1 looked into the source or build tree"
    fi
  else
    "$@" > "$log" 2>&1 || status=$?
  fi
  cat "$log"
  return "$status"
}

# The core's link interface: Eigen, and fmt as a link-only dependency of
# the static library; never OpenMP, never nlohmann_json (header-only, so a
# core consumer need not have it).
core_links="$(grep -A3 'set_target_properties(f111sim::core' "$prefix"/lib*/cmake/f111sim/f111sim-core-targets.cmake |
  sed -n 's/.*INTERFACE_LINK_LIBRARIES "\(.*\)".*/\1/p')"
echo "f111sim::core INTERFACE_LINK_LIBRARIES: $core_links"
case "$core_links" in *OpenMP*) fail "OpenMP is in f111sim::core's link interface" ;; esac
case "$core_links" in *nlohmann*) fail "nlohmann_json is in f111sim::core's link interface" ;; esac
for item in ${core_links//;/ }; do
  case "$item" in *fmt* | *nlohmann*) [[ "$item" == '\$<LINK_ONLY:'* || "$item" == '$<LINK_ONLY:'* ]] ||
    fail "$item is a usage requirement of f111sim::core" ;; esac
done

echo "== no installed file names the source or the build tree"
"$python" "$work/check_no_tree_paths.py" "$prefix" "$source_dir" "$build_dir" ||
  fail "an installed file names the source or the build tree"

check_app() {
  echo "== installed app"
  run "$prefix/bin/f111sim" trim --mass-kg 30000 --sweep-deg 26 --mach 0.7 --altitude-ft 400 ||
    fail "the installed app exited with status $?"

  echo "== app outside any prefix"
  # (with a shared build's libraries, so that the copy is complete: its
  # RUNPATH is $ORIGIN/../lib)
  mkdir -p "$work/elsewhere/bin" "$work/elsewhere/lib"
  cp "$prefix/bin/f111sim" "$work/elsewhere/bin/"
  cp -P "$prefix"/lib/libf111sim*.so* "$work/elsewhere/lib/" 2> /dev/null || true
  # No data folder: the built-in database, said on stderr with the paths tried.
  run "$work/elsewhere/bin/f111sim" trim --mass-kg 30000 --sweep-deg 26 --mach 0.7 \
    --altitude-ft 400 || fail "the app without data exited with status $?"
  grep -q 'using the built-in database "windtunnel"' "$work/run.log" ||
    fail "the app did not say it used the built-in database"
  grep -q "$work/elsewhere/share/f111sim" "$work/run.log" || fail "the note does not list the paths tried"
  grep "Alpha (deg)" "$work/run.log" > "$work/alpha-builtin.txt"
  # ... the same trim as the prefix's files give.
  run "$prefix/bin/f111sim" trim --mass-kg 30000 --sweep-deg 26 --mach 0.7 --altitude-ft 400 > /dev/null
  grep "Alpha (deg)" "$work/run.log" | cmp -s - "$work/alpha-builtin.txt" ||
    fail "the built-in database trims differently from the installed files"
  # A bad F111_DATA_DIR is an error naming it, not a silent fallback.
  status=0
  F111_DATA_DIR="$work/nonexistent" run "$work/elsewhere/bin/f111sim" trim --mass-kg 30000 \
    --sweep-deg 26 --mach 0.7 --altitude-ft 400 || status=$?
  [ "$status" = 2 ] || fail "expected exit status 2 with a bad F111_DATA_DIR, got $status"
  grep -q "F111_DATA_DIR" "$work/run.log" || fail "the message does not name F111_DATA_DIR"
  F111_DATA_DIR="$prefix/share/f111sim" run "$work/elsewhere/bin/f111sim" trim --mass-kg 30000 \
    --sweep-deg 26 --mach 0.7 --altitude-ft 400 || fail "F111_DATA_DIR was not honoured"
  grep -q "built-in" "$work/run.log" && fail "F111_DATA_DIR given, yet the built-in database was used"
  # A shared library finds the data relative to itself (dladdr), whichever
  # executable loads it.
  if compgen -G "$prefix/lib/libf111sim_core.so*" > /dev/null; then
    echo "== app outside the prefix with the prefix's shared library"
    rm "$work"/elsewhere/lib/libf111sim*
    LD_LIBRARY_PATH="$prefix/lib" run "$work/elsewhere/bin/f111sim" trim --mass-kg 30000 \
      --sweep-deg 26 --mach 0.7 --altitude-ft 400 || fail "the library did not find data beside itself"
  fi
}

# Every CMake project in examples/ builds against the moved prefix and its
# program (named after the folder) exits 0.
examples=0
for project in "$work"/examples/*/CMakeLists.txt; do
  dir="$(dirname "$project")"; name="$(basename "$dir")"
  echo "== example $name"
  cmake -S "$dir" -B "$work/build-$name" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
    > "$work/configure-$name.log" 2>&1 || { cat "$work/configure-$name.log"; fail "configuring $name"; }
  cmake --build "$work/build-$name" > "$work/build-$name.log" 2>&1 ||
    { cat "$work/build-$name.log"; fail "building $name"; }
  [ -x "$work/build-$name/$name" ] || fail "examples/$name builds no program named $name"
  run "$work/build-$name/$name" || fail "examples/$name exited with status $?"
  examples=$((examples + 1))
done
[ "$examples" -ge 3 ] || fail "only $examples example projects found"
# A static program links the built-in database's 4.4 MB only if it asks for it.
if [ -f "$prefix/lib/libf111sim_core.a" ]; then
  # (nm's output saved first: grep -q would end the pipe early under pipefail)
  nm "$work/build-builtin_database/builtin_database" > "$work/nm-builtin.txt"
  nm "$work/build-trim_and_print/trim_and_print" > "$work/nm-trim.txt"
  grep -q f111_builtin_aero_windtunnel_begin "$work/nm-builtin.txt" ||
    fail "builtin_database does not hold the built-in database"
  ! grep -q f111_builtin_ "$work/nm-trim.txt" ||
    fail "trim_and_print, which loads files, links the built-in database"
  echo "the built-in database is linked into builtin_database only, not into trim_and_print"
fi

# The installed app (if built) finds the data relative to itself; a copy
# outside any prefix uses the built-in database and says so, listing the
# paths tried; a bad F111_DATA_DIR is an InputError (exit 2, no abort), a
# good one names the data.
if [ -x "$prefix/bin/f111sim" ]; then
  check_app
else
  echo "== no installed app (F111_BUILD_APP=OFF): app checks skipped"
fi
[ ! -x "$prefix/bin/f111sim" ] || bash "$work/check_installed_docs.sh" "$prefix" || fail "installed docs"

# pkg-config, relocatable through ${pcfiledir}: the full library, then the core.
echo "== pkg-config"
export PKG_CONFIG_PATH="$(echo "$prefix"/lib*/pkgconfig)"
data_dir="$(pkg-config --variable=datadir f111sim)"
# For a shared build the consumers must find the libraries at run time.
rpath="-Wl,-rpath,$(pkg-config --variable=libdir f111sim)"
[ -d "$data_dir/database" ] || fail "pkg-config's datadir $data_dir has no database/"
# The consumers are built with the library's compiler and flags where the
# caller gives them (CXX, CXXFLAGS, LDFLAGS: scripts/sanitize.sh does, since an
# instrumented library links only into instrumented programs); CMake reads
# the same variables for the example projects above.
cxx="${CXX:-c++}"
# shellcheck disable=SC2046,SC2086
"$cxx" -std=c++20 -O1 ${CXXFLAGS:-} "$work/pkgconfig_consumer.cc" -o "$work/pkgconfig_consumer" \
  -DF111SIM_DATA_DIR="\"$data_dir\"" "$rpath" $(pkg-config --cflags --libs f111sim) ${LDFLAGS:-}
run "$work/pkgconfig_consumer" || fail "the pkg-config consumer exited with status $?"
# shellcheck disable=SC2046,SC2086
"$cxx" -std=c++20 -O1 ${CXXFLAGS:-} "$work/examples/trim_and_print/main.cc" -o "$work/trim_core_pc" \
  -DF111SIM_DATA_DIR="\"$(pkg-config --variable=datadir f111sim-core)\"" \
  "$rpath" $(pkg-config --cflags --libs f111sim-core) ${LDFLAGS:-}
run "$work/trim_core_pc" || fail "trim_and_print built with f111sim-core.pc exited with status $?"
# The C API through f111sim-c.pc: the C example as strict C99 with the C
# compiler alone (no C++ flags or libraries on its line).
cc="${CC:-cc}"
# shellcheck disable=SC2046,SC2086
"$cc" -std=c99 -Wall -Wextra -pedantic -Werror -O1 ${CFLAGS:-} \
  "$work/examples/c_trim_and_fly/c_trim_and_fly.c" -o "$work/c_trim_and_fly_pc" \
  -DF111SIM_DATA_DIR="\"$(pkg-config --variable=datadir f111sim-c)\"" \
  "-Wl,-rpath,$(pkg-config --variable=libdir f111sim-c)" $(pkg-config --cflags --libs f111sim-c) -lm \
  ${LDFLAGS:-}
run "$work/c_trim_and_fly_pc" || fail "c_trim_and_fly built with f111sim-c.pc exited with status $?"
echo "all $examples examples and the pkg-config consumers ran against the moved prefix"
