# Shell helpers for the tests that run f111sim or install the build; source
# it from a test script:
#   source "$(dirname "$0")/../support/cli_helpers.sh"
# expect_status, expect_in and run_expect print $out and $err (the files a
# run's stdout and stderr go to) when they fail; run_expect runs $bin.

# Makes a temporary folder $work, removed when the script exits.
make_work_dir() {
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
}

# The start of a command-line test, `<script> <f111sim binary> <case>`:
# sets $bin, $case_name, $repo (the source tree), and $out and $err in a
# fresh $work.
start_cli_test() {
  bin="$1"
  case_name="$2"
  repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
  make_work_dir
  out="$work/stdout"; err="$work/stderr"
}

# Installs the build folder $1 to $work/prefix, its log in $work/install.log.
install_to_work_prefix() {
  cmake --install "$1" --prefix "$work/prefix" > "$work/install.log"
}

expect_status() {  # expected actual
  if [ "$1" != "$2" ]; then
    echo "expected exit status $1, got $2"; echo "stdout:"; cat "$out"; echo "stderr:"; cat "$err"; exit 1
  fi
}

expect_in() {  # file pattern
  if ! grep -q -- "$2" "$1"; then echo "missing '$2' in:"; cat "$1"; exit 1; fi
}

# Runs $bin with the arguments, stdout to $out and stderr to $err, and
# checks its exit status.
run_expect() {  # expected_status argument...
  local expected="$1"
  shift
  "$bin" "$@" > "$out" 2> "$err"
  expect_status "$expected" $?
}
