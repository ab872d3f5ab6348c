#!/usr/bin/env bash
# The f111sim command-line contract: exit statuses, JSON keys, messages.
#   cli_test.sh <f111sim binary> <case>
set -uo pipefail
source "$(dirname "$0")/../support/cli_helpers.sh"
start_cli_test "$@"
fixtures="$repo/tests/scenario/fixtures"

case "$case_name" in
  atmosphere_json)
    run_expect 0 atmosphere --altitude-ft 400 --mach 0.7 --json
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
    run_expect 0 atmosphere --altitude-ft 400 --tas-mps 237.736 --json
    expect_in "$out" '"mach": 0.6999'
    ;;
  atmosphere_text)
    run_expect 0 atmosphere --altitude-ft 25000
    expect_in "$out" "pressure"
    ;;
  atmosphere_out_of_range)
    run_expect 2 atmosphere --altitude-ft 70000
    expect_in "$err" "altitude_ft = 70000"
    expect_in "$err" "0 to 65000 ft"
    ;;
  atmosphere_negative)
    run_expect 2 atmosphere --altitude-ft -5
    expect_in "$err" "altitude_ft = -5"
    ;;
  atmosphere_both_speeds)
    run_expect 2 atmosphere --altitude-ft 400 --mach 0.7 --tas-mps 200
    expect_in "$err" "excludes"
    ;;
  atmosphere_missing_altitude)
    run_expect 2 atmosphere --mach 0.7
    expect_in "$err" "altitude-ft"
    ;;
  atmosphere_not_a_number)
    run_expect 2 atmosphere --altitude-ft high
    expect_in "$err" "high"
    ;;
  no_subcommand)
    run_expect 2
    ;;
  unknown_subcommand)
    run_expect 2 fly
    expect_in "$err" "fly"
    ;;
  help)
    run_expect 0 --help
    for sub in atmosphere trim run validate; do expect_in "$out" "$sub"; done
    for sub in atmosphere trim run validate; do
      run_expect 0 "$sub" --help
    done
    ;;
  version)
    run_expect 0 --version
    expect_in "$out" "f111sim [0-9]"
    ;;
  trim_json)
    run_expect 0 trim --mass-kg 30000 --sweep-deg 26 --mach 0.7 --altitude-ft 400 --json
    python3 - "$out" <<'PY' || exit 1
import json, sys
d = json.load(open(sys.argv[1]))
for k in ["converged", "iterations", "alpha_deg", "beta_deg", "elevator_deg", "thrust_N", "throttle",
          "tas_mps", "mach", "altitude_ft", "theta_deg", "stick_lon", "mass_kg", "sweep_deg",
          "max_residual"]:
    assert k in d, k
assert d["converged"] is True
# Appendix E within the calibration tolerances of the database issue.
assert abs(d["alpha_deg"] - 2.35325) < 0.1, d["alpha_deg"]
assert abs(d["elevator_deg"] - 0.60120) < 0.2, d["elevator_deg"]
assert abs(d["thrust_N"] / 40120.492 - 1) < 0.03, d["thrust_N"]
assert abs(d["throttle"] - 3.08215) < 0.1, d["throttle"]
assert abs(d["tas_mps"] - 237.74) < 0.01, d["tas_mps"]
assert abs(d["stick_lon"]) < 1e-4
assert d["max_residual"] < 1e-8
PY
    ;;
  trim_text)
    run_expect 0 trim --mass-kg 30000 --sweep-deg 26 --tas-mps 237.74 --altitude-ft 400
    expect_in "$out" "Longitudinal Stick"
    expect_in "$out" "Thrust (N)"
    expect_in "$out" "Alt (ft)"
    ;;
  trim_mass_out_of_range)
    run_expect 2 trim --mass-kg 20000 --sweep-deg 26 --mach 0.7 --altitude-ft 400
    expect_in "$err" "mass 20000 kg is outside 22600 to 40800 kg"
    ;;
  trim_sweep_out_of_range)
    run_expect 2 trim --mass-kg 30000 --sweep-deg 80 --mach 0.7 --altitude-ft 400
    expect_in "$err" "sweep_deg = 80"
    expect_in "$err" "16 to 72.5"
    ;;
  trim_insufficient_thrust)
    run_expect 2 trim --mass-kg 40800 --sweep-deg 16 --mach 0.9 --altitude-ft 100 --drag-index 1500
    expect_in "$err" "not enough thrust"
    ;;
  trim_lift_limit)
    run_expect 2 trim --mass-kg 40800 --sweep-deg 72.5 --mach 0.3 --altitude-ft 45000
    expect_in "$err" "lift"
    ;;
  trim_missing_speed)
    run_expect 2 trim --mass-kg 30000 --sweep-deg 26 --altitude-ft 400
    expect_in "$err" "--mach or --tas-mps"
    ;;
  trim_unknown_database)
    run_expect 2 trim --mass-kg 30000 --sweep-deg 26 --mach 0.7 --altitude-ft 400 --database real
    expect_in "$err" "real"
    expect_in "$err" "windtunnel"
    ;;
  trim_negative_drag_index)
    run_expect 2 trim --mass-kg 30000 --sweep-deg 26 --mach 0.7 --altitude-ft 400 --drag-index -3
    expect_in "$err" "drag_index = -3"
    ;;
  validate_valid)
    run_expect 0 validate "$repo/data/scenarios/appendix_e.json"
    expect_in "$out" "appendix_e.json: valid (2 manoeuvres)"
    ;;
  validate_every_manoeuvre_type)
    run_expect 0 validate "$fixtures/valid/every_manoeuvre.json"
    expect_in "$out" "every_manoeuvre.json: valid (10 manoeuvres)"
    ;;
  validate_all_problems)
    run_expect 2 validate "$fixtures/invalid/several_problems.json"
    f="$fixtures/invalid/several_problems.json"
    expect_in "$err" "^$f: /aircraft/mass_kg: 50000 kg is out of range; allowed: a number from 22600 to 40800 kg$"
    expect_in "$err" "^$f: /aircraft/database: unknown value \"wind_tunnel\" (did you mean \"windtunnel\"?)"
    expect_in "$err" "^$f: /trim/altitude_ft: missing required key \"altitude_ft\""
    expect_in "$err" "^$f: /manoeuvres/0/delay: unknown key \"delay\" (did you mean \"delay_s\"?)"
    expect_in "$err" "^$f: /manoeuvres/1/bank_deg: expected a number, got a string \"sixty\""
    expect_in "$err" "^$f: /title: expected a string"
    expect_in "$err" "invalid, 8 problems"
    if [ "$(grep -c "^$f: /" "$err")" != 8 ]; then echo "expected 8 problem lines:"; cat "$err"; exit 1; fi
    ;;
  validate_ill_formed_manoeuvre)
    run_expect 2 validate "$fixtures/invalid_semantic/fall_before_rise.json"
    expect_in "$err" "fall_before_rise.json: /manoeuvres/0/fall_time_s: .*fall time.*; allowed: >= rise_time_s (3)"
    ;;
  validate_syntax_error)
    run_expect 2 validate "$fixtures/invalid/syntax_error.json"
    expect_in "$err" "syntax_error.json:3:10: JSON syntax error"
    ;;
  validate_missing_file)
    run_expect 2 validate /no/such/scenario.json
    expect_in "$err" "/no/such/scenario.json: (document): no such file"
    ;;
  validate_no_file)
    run_expect 2 validate
    expect_in "$err" "scenario file"
    ;;
  run_rejects_invalid_scenario)
    run_expect 2 run "$fixtures/invalid/several_problems.json" --out "$work/run_invalid"
    expect_in "$err" "several_problems.json: /aircraft/mass_kg: 50000 kg is out of range"
    expect_in "$err" "several_problems.json: /manoeuvres/1/bank_deg"
    ;;
  validate_schema)
    run_expect 0 validate --schema
    python3 - "$out" "$repo/docs/scenario.schema.json" <<'PY' || exit 1
import json, sys
printed, published = (json.load(open(p)) for p in sys.argv[1:3])
assert printed["$schema"] == "https://json-schema.org/draft/2020-12/schema", printed["$schema"]
assert printed == published, "docs/scenario.schema.json differs from f111sim validate --schema"
PY
    ;;
  *) echo "unknown case $case_name"; exit 1 ;;
esac
echo "ok $case_name"
