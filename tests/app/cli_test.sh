#!/usr/bin/env bash
# The f111sim command-line contract: exit statuses, JSON keys, messages.
#   cli_test.sh <f111sim binary> <case>
set -uo pipefail
bin="$1"
case_name="$2"
out="$(mktemp)"; err="$(mktemp)"
trap 'rm -f "$out" "$err"' EXIT

expect_status() {  # expected actual
  if [ "$1" != "$2" ]; then
    echo "expected exit status $1, got $2"; echo "stdout:"; cat "$out"; echo "stderr:"; cat "$err"; exit 1
  fi
}
expect_in() {  # file pattern
  if ! grep -q -- "$2" "$1"; then echo "missing '$2' in:"; cat "$1"; exit 1; fi
}

case "$case_name" in
  atmosphere_json)
    "$bin" atmosphere --altitude-ft 400 --mach 0.7 --json > "$out" 2> "$err"; expect_status 0 $?
    python3 - "$out" <<'PY' || exit 1
import json, sys
d = json.load(open(sys.argv[1]))
keys = {"pressure_Pa", "temperature_K", "density_kgpm3", "sound_speed_mps", "mach", "tas_mps", "qbar_Pa"}
assert set(d) == keys, f"keys {sorted(d)}"
assert abs(d["tas_mps"] - 237.74) < 0.01, d["tas_mps"]
assert abs(d["qbar_Pa"] - 34225.8) < 0.5, d["qbar_Pa"]
PY
    ;;
  atmosphere_tas)
    "$bin" atmosphere --altitude-ft 400 --tas-mps 237.736 --json > "$out" 2> "$err"; expect_status 0 $?
    expect_in "$out" '"mach": 0.6999'
    ;;
  atmosphere_text)
    "$bin" atmosphere --altitude-ft 25000 > "$out" 2> "$err"; expect_status 0 $?
    expect_in "$out" "pressure"
    ;;
  atmosphere_out_of_range)
    "$bin" atmosphere --altitude-ft 70000 > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "altitude_ft = 70000"
    expect_in "$err" "0 to 65000 ft"
    ;;
  atmosphere_negative)
    "$bin" atmosphere --altitude-ft -5 > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "altitude_ft = -5"
    ;;
  atmosphere_both_speeds)
    "$bin" atmosphere --altitude-ft 400 --mach 0.7 --tas-mps 200 > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "excludes"
    ;;
  atmosphere_missing_altitude)
    "$bin" atmosphere --mach 0.7 > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "altitude-ft"
    ;;
  atmosphere_not_a_number)
    "$bin" atmosphere --altitude-ft high > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "high"
    ;;
  no_subcommand)
    "$bin" > "$out" 2> "$err"; expect_status 2 $?
    ;;
  unknown_subcommand)
    "$bin" fly > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "fly"
    ;;
  help)
    "$bin" --help > "$out" 2> "$err"; expect_status 0 $?
    for sub in atmosphere trim run validate; do expect_in "$out" "$sub"; done
    for sub in atmosphere trim run validate; do
      "$bin" "$sub" --help > "$out" 2> "$err"; expect_status 0 $?
    done
    ;;
  version)
    "$bin" --version > "$out" 2> "$err"; expect_status 0 $?
    expect_in "$out" "f111sim [0-9]"
    ;;
  *) echo "unknown case $case_name"; exit 1 ;;
esac
echo "ok $case_name"
