#!/usr/bin/env bash
# Installs f111sim's build and test dependencies from Debian packages.
# Idempotent: packages already present are skipped, and `apt-get update`
# runs at most once, only when something is missing.
set -euo pipefail

packages=(
  cmake g++ make            # toolchain (normally preinstalled)
  libeigen3-dev             # linear algebra: trim Jacobians, linearisation, splines
  libfmt-dev                # formatting of reports and messages
  nlohmann-json3-dev        # scenario, table and summary JSON
  catch2                    # unit tests (v2 on Debian 12)
  libcli11-dev              # command-line parsing for the f111sim app
  libbenchmark-dev          # bench/ (Google Benchmark)
  libnlopt-dev              # f111sim tune: NLopt's derivative-free optimisers (src/tune)
  python3                   # the CLI contract tests parse JSON output with it
  python3-jsonschema        # tests/scenario: shipped scenarios against docs/scenario.schema.json
  python3-matplotlib        # f111sim-plot: report-style figures of runs and studies (headless Agg)
  parallel                  # tests/batch: a matrix flown as shards under GNU parallel, then merged
  pkg-config                # tests/install: builds a consumer with pkg-config --cflags --libs f111sim
  util-linux                # tests/install: unshare -m hides the checkout from the installed examples
  strace                    # tests/install: the fallback check where unshare -m is not allowed
  python3-dev               # the Python package f111sim: headers of the extension module
  pybind11-dev              # the Python package f111sim: C++ bindings (python/_f111sim)
  python3-pybind11          # the same, as Python sees it (pybind11.get_cmake_dir)
  python3-numpy             # the Python package f111sim: state and time histories as arrays
  python3-pandas            # f111sim RunResult/BatchResult.to_pandas() and its tests
  python3-pytest            # tests/python (falls back to unittest without it)
  python3-scipy             # tests/environment: Welch PSD of the Dryden turbulence (scipy.signal)
  clang-14                  # scripts/sanitize.sh: ASan+UBSan suite and the libFuzzer targets
  libclang-rt-14-dev        # libFuzzer and the sanitizer runtimes for clang-14
  libomp-14-dev             # OpenMP (src/batch) when building with clang-14
  clang-format              # tests/format (skipped, not passed, without it)
  groff-base                # tests/docs: the man page f111sim.1 rendered with warnings on
  man-db                    # tests/docs: the same through man -l
  bsdextrautils             # tests/docs: col -b, man's output as plain text
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all dependencies present"
  exit 0
fi

echo "setup-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
