#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer,
# in one command, in its own build folder (default build-sanitize), with
# clang-14 so that the libFuzzer targets (tests/fuzz) are built and their
# smoke runs are part of the suite (docs/robustness.md).
#
#   bash scripts/sanitize.sh [BUILD_DIR] [ctest arguments...]
#   e.g. bash scripts/sanitize.sh build-sanitize -R 'scenario: '
#
# Needs clang-14 and libclang-rt-14-dev (scripts/setup-deps.sh). JOBS sets
# the build's and the suite's parallelism (default 2); TARGETS (space
# separated) builds only those targets, for a partial run.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build-sanitize}
shift || true
JOBS=${JOBS:-2}
CXX_BIN=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$CXX_BIN" ]; then
  echo "sanitize.sh: clang++-14 not found (apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 2
fi
# The C API's C programs (tests/c_api, examples/c_trim_and_fly) with the
# matching C compiler.
CC_BIN=$(command -v clang-14 || command -v clang || echo cc)
SANITIZE="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
LAUNCHER=()
if command -v ccache > /dev/null; then LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# fuzzer-no-link: coverage instrumentation of the library for the fuzz
# targets; it does not change what the other tests do.
# -O1 and line tables only: what ASan recommends, and a third quicker to
# build than -O2 -g on a shared 2-core machine.
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CXX_BIN" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$SANITIZE -fsanitize=fuzzer-no-link" \
  -DCMAKE_C_COMPILER="$CC_BIN" -DCMAKE_C_FLAGS="$SANITIZE" \
  -DCMAKE_EXE_LINKER_FLAGS="$SANITIZE" -DCMAKE_SHARED_LINKER_FLAGS="$SANITIZE" \
  -DF111_FUZZ=ON -DF111_BUILD_BENCHMARKS=OFF "${LAUNCHER[@]}"
cmake --build "$BUILD_DIR" -j"$JOBS" ${TARGETS:+--target $TARGETS}
# halt_on_error: a sanitizer report fails the test that triggered it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The install test builds the examples against the installed, instrumented
# library: with the same compiler and flags (CMake and run_installed.sh read
# these).
export CXX="$CXX_BIN" CXXFLAGS="$SANITIZE -fsanitize=fuzzer-no-link" LDFLAGS="$SANITIZE"
export CC="$CC_BIN" CFLAGS="$SANITIZE"
# The Python tests (and the FMU's, whose importer is Python) load the
# instrumented extension into an uninstrumented interpreter, which needs the ASan runtime preloaded and reports CPython's
# own allocations as leaks; they are left to the ordinary build
# (scripts/test.sh) unless F111_SANITIZE_PYTHON=1.
exclude=()
if [ "${F111_SANITIZE_PYTHON:-0}" != 1 ]; then exclude=(-E '^(python|fmu): '); fi
ctest --test-dir "$BUILD_DIR" -j"$JOBS" --output-on-failure "${exclude[@]}" "$@"
