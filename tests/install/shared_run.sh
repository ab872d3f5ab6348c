#!/usr/bin/env bash
# The part of shared_install.sh that runs with the trees out of reach.
#   shared_run.sh <work> <source dir> <main build> <shared build> hidden|strace
set -euo pipefail
work="$1"; source_dir="$2"; main_build="$3"; shared_build="$4"; mode="$5"
prefix="$work/prefix"
unset F111_DATA_DIR LD_LIBRARY_PATH

fail() { echo "FAILED: $*"; exit 1; }

# The working folder may lie in a hidden tree; Debian's python3 (a pyenv shim
# on PATH would look for its settings there).
cd "$work"
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3

if [ "$mode" = hidden ]; then
  for tree in "$source_dir" "$main_build" "$shared_build"; do
    [ ! -d "$tree" ] || [ -z "$(ls -A "$tree")" ] || fail "$tree is still visible"
  done
fi
[ ! -e "$prefix/share/f111sim" ] || fail "the prefix's data folder is still there"

# Runs a program; in strace mode fails if it opened anything under a tree.
run() {
  local log="$work/run.log" status=0
  if [ "$mode" = strace ]; then
    strace -f -qq -e trace=file -o "$work/strace.log" "$@" > "$log" 2>&1 || status=$?
    if grep -E "\"($source_dir|$main_build|$shared_build)(/|\")" "$work/strace.log"; then
      cat "$log"; fail "$1 looked into the source or a build tree"
    fi
  else
    "$@" > "$log" 2>&1 || status=$?
  fi
  cat "$log"
  return "$status"
}

# Whether a log holds the text, CMake's line wrapping undone.
log_has() { tr -s ' \n' '  ' < "$1" | grep -qF -- "$2"; }

dynamic() {
  readelf -d "$1" > "$work/readelf.txt"
  sed -n "s/.*($2) *[^[]*\[\(.*\)\]/\1/p" "$work/readelf.txt"
}

echo "== SONAMEs and RUNPATHs"
version="$(sed -n 's/^set(PACKAGE_VERSION "\(.*\)")$/\1/p' "$prefix"/lib/cmake/f111sim/f111simConfigVersion.cmake)"
[ -n "$version" ] || fail "no PACKAGE_VERSION in f111simConfigVersion.cmake"
soversion="${version%.*}"  # 0.x: major.minor
for library in f111sim_core f111sim f111sim_tune f111sim_c; do
  file="$prefix/lib/lib$library.so.$version"
  [ -f "$file" ] || fail "no versioned shared library $file"
  [ "$(dynamic "$file" SONAME)" = "lib$library.so.$soversion" ] ||
    fail "$file: SONAME $(dynamic "$file" SONAME), expected lib$library.so.$soversion"
  [ "$(readlink "$prefix/lib/lib$library.so")" = "lib$library.so.$soversion" ] ||
    fail "lib$library.so does not link to its SONAME"
  [ "$(dynamic "$file" RUNPATH)" = '$ORIGIN' ] || fail "$file: RUNPATH $(dynamic "$file" RUNPATH)"
  echo "lib$library.so.$version: SONAME lib$library.so.$soversion, RUNPATH \$ORIGIN"
done
dynamic "$prefix/lib/libf111sim.so.$version" NEEDED | grep -qx "libf111sim_core.so.$soversion" ||
  fail "libf111sim.so does not need libf111sim_core.so.$soversion"
[ "$(dynamic "$prefix/bin/f111sim" RUNPATH)" = '$ORIGIN/../lib' ] ||
  fail "bin/f111sim: RUNPATH $(dynamic "$prefix/bin/f111sim" RUNPATH)"
dynamic "$prefix/bin/f111sim" NEEDED | grep -qx "libf111sim.so.$soversion" ||
  fail "bin/f111sim does not need libf111sim.so.$soversion"

echo "== no installed file names a tree"
"$python" "$work/check_no_tree_paths.py" "$prefix" "$source_dir" "$main_build" "$shared_build" ||
  fail "an installed file names the source or a build tree"

echo "== pkg-config: a shared core needs no -lfmt"
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
core_libs="$(pkg-config --libs f111sim-core)"
echo "f111sim-core Libs: $core_libs; with --static: $(pkg-config --static --libs f111sim-core)"
case " $core_libs " in *-lfmt*) fail "a shared core's Libs name fmt" ;; esac
case " $(pkg-config --static --libs f111sim-core) " in *-lfmt*) ;; *) fail "Libs.private lacks fmt" ;; esac

# fmt's and nlohmann_json's packages (and OpenMP's, NLopt's) made unfindable.
hidden_packages=(-DCMAKE_DISABLE_FIND_PACKAGE_fmt=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_OpenMP=ON -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON)
configure() {  # project build-dir extra-options...
  local project="$1" build="$2"; shift 2
  cmake -S "$project" -B "$build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "$@" \
    > "$build.log" 2>&1
}

echo "== find_package(f111sim COMPONENTS core), fmt and nlohmann_json hidden, no data folder"
configure "$work/examples/builtin_database" "$work/build-builtin" "${hidden_packages[@]}" ||
  { cat "$work/build-builtin.log"; fail "configuring the core-only consumer"; }
cmake --build "$work/build-builtin" > "$work/build-builtin-make.log" 2>&1 ||
  { cat "$work/build-builtin-make.log"; fail "building the core-only consumer"; }
consumer="$work/build-builtin/builtin_database"
dynamic "$consumer" NEEDED | grep -qx "libf111sim_core.so.$soversion" ||
  fail "the consumer does not need libf111sim_core.so.$soversion"
! dynamic "$consumer" NEEDED | grep -q "libfmt" || fail "the consumer links fmt"
run "$consumer" windtunnel || fail "the core-only consumer exited with status $?"
grep -q "windtunnel from: built-in" "$work/run.log" || fail "the consumer did not use the built-in database"
status=0
run "$consumer" "wind tunnel" || status=$?
[ "$status" = 2 ] && grep -q "windtunnel, flighttest" "$work/run.log" ||
  fail "an unknown built-in name: status $status, the allowed names not given"

echo "== the hiding is real: a full-component consumer fails under it, naming what is missing"
configure "$work/examples/consumer" "$work/build-full-control" ||
  { cat "$work/build-full-control.log"; fail "the full consumer does not configure without the hiding"; }
if configure "$work/examples/consumer" "$work/build-full-hidden" "${hidden_packages[@]}"; then
  fail "the full consumer configured with nlohmann_json hidden"
fi
cat "$work/build-full-hidden.log"
for expected in "at $prefix:" 'component "full" needs the package nlohmann_json' \
  'The components are: core (f111sim::core)'; do
  log_has "$work/build-full-hidden.log" "$expected" || fail "the message lacks: $expected"
done

echo "== an unknown component: named, with the components there are"
mkdir -p "$work/probe"
cat > "$work/probe/CMakeLists.txt" << 'PROBE'
cmake_minimum_required(VERSION 3.20)
project(probe LANGUAGES CXX)
find_package(f111sim REQUIRED COMPONENTS core ${PROBE_COMPONENTS} OPTIONAL_COMPONENTS ${PROBE_OPTIONAL})
message(STATUS "probe: core ${f111sim_core_FOUND}, optional ${PROBE_OPTIONAL} '${f111sim_${PROBE_OPTIONAL}_FOUND}'")
PROBE
if configure "$work/probe" "$work/build-probe-unknown" -DPROBE_COMPONENTS=nosuch; then
  fail "an unknown component was accepted"
fi
log_has "$work/build-probe-unknown.log" 'there is no component "nosuch"' ||
  { cat "$work/build-probe-unknown.log"; fail "the unknown component is not named"; }
log_has "$work/build-probe-unknown.log" "The components are: core (f111sim::core), full (f111sim::f111sim)" ||
  fail "the message does not list the components"
configure "$work/probe" "$work/build-probe-optional" -DPROBE_OPTIONAL=full "${hidden_packages[@]}" ||
  { cat "$work/build-probe-optional.log"; fail "an optional component that cannot load failed the package"; }
grep -q "probe: core TRUE, optional full 'FALSE'" "$work/build-probe-optional.log" ||
  { cat "$work/build-probe-optional.log"; fail "f111sim_full_FOUND is not FALSE"; }

echo "== the app, no LD_LIBRARY_PATH, no data folder: the built-in database"
run "$prefix/bin/f111sim" trim --mass-kg 30000 --sweep-deg 26 --mach 0.7 --altitude-ft 400 ||
  fail "the installed app exited with status $?"
grep -q 'using the built-in database "windtunnel"' "$work/run.log" || fail "the app did not say it used the built-in database"
echo "all shared-library checks passed against the moved prefix"
