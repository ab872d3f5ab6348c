#!/usr/bin/env bash
# What `f111sim run` makes of the flight's outcomes: every end other than a
# completed plan is exit 1 with summary.json saying which (failure.kind,
# reason, the manoeuvre's index and JSON pointer), the outputs so far
# kept; a rate the model cannot be integrated at is refused (exit 2).
# Usage: cli_flight_test.sh <f111sim> <case>
set -uo pipefail
source "$(dirname "$0")/../support/cli_helpers.sh"
start_cli_test "$@"

# Appendix E with its manoeuvre list replaced by $1 (a JSON array).
scenario_with() {
  python3 - "$repo/data/scenarios/appendix_e.json" "$1" > "$work/s.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d.pop("$schema", None)
d["manoeuvres"] = json.loads(sys.argv[2])
print(json.dumps(d))
PY
}

# summary.json's failure as "kind manoeuvre pointer" (and its status).
summary_failure() {
  python3 - "$work/out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = s["failure"]
print(s["status"], f["kind"], f["manoeuvre"], f["pointer"])
print(f["reason"])
PY
}

turn='{"type": "level_turn", "direction": "right", "termination": "duration", "bank_duration_s": 18,
       "specification": "normal_accel", "normal_accel_g": 3, "delay_s": 2, "duration_s": 30}'

case "$case_name" in
  rate_below_rk4_bound)
    run_expect 2 run "$repo/data/scenarios/appendix_e.json" --out "$work/out" --rate-hz 40
    expect_in "$err" "rate-hz"
    scenario_with "[$turn]"
    python3 -c "import json; d=json.load(open('$work/s.json')); d['simulation_rate_hz']=50; json.dump(d, open('$work/s.json','w'))"
    run_expect 2 run "$work/s.json" --out "$work/out"
    expect_in "$err" "simulation_rate_hz"
    [ ! -e "$work/out/summary.json" ] || { echo "a refused scenario wrote a summary"; exit 1; }
    ;;
  manoeuvre_rejected_mid_flight)
    # The second segment starts above the dive-and-climb's ceiling: the
    # design cannot fly from there (§4.8) — a run failure, not bad input.
    scenario_with "[$turn, {\"type\": \"dive_climb\", \"throttle\": {\"mode\": \"constant_throttle\"},
       \"sequence\": \"climb\", \"gamma_max_deg\": 10, \"altitude_max_ft\": 300,
       \"normal_accel_max_g\": 3, \"normal_accel_min_g\": 0, \"delay_s\": 1, \"duration_s\": 20}]"
    run_expect 1 run "$work/s.json" --out "$work/out"
    summary_failure > "$work/failure.txt"
    expect_in "$work/failure.txt" "failed manoeuvre_rejected 2 /manoeuvres/1"
    expect_in "$work/failure.txt" "manoeuvre 2 (dive_climb) cannot start at t = 29.983 s"
    # The first manoeuvre's rows are kept: 30 s at 10 Hz.
    rows=$(($(wc -l < "$work/out/all.csv") - 1))
    [ "$rows" -ge 300 ] || { echo "all.csv kept $rows rows"; exit 1; }
    ;;
  ground_contact)
    # A push-over from 400 ft by α: the ground comes first.
    scenario_with '[{"type": "pullup", "throttle": {"mode": "constant_throttle"},
       "specification": "alpha_change", "alpha_change_deg": -2, "alpha_rate_degps": 2,
       "hold_s": 30, "delay_s": 1, "duration_s": 40}]'
    run_expect 1 run "$work/s.json" --out "$work/out"
    summary_failure > "$work/failure.txt"
    expect_in "$work/failure.txt" "failed ground_contact 1 /manoeuvres/0"
    expect_in "$work/failure.txt" "ground contact at t = .* sink rate"
    expect_in "$err" "ground contact"
    ;;
  duration_too_long)
    scenario_with '[{"type": "throttle_step", "change_mode": "absolute", "throttle_change": 1, "hold_s": 1, "delay_s": 1,
       "duration_s": 1e18}]'
    run_expect 1 run "$work/s.json" --out "$work/out"
    summary_failure > "$work/failure.txt"
    expect_in "$work/failure.txt" "failed manoeuvre_rejected 1 /manoeuvres/0"
    expect_in "$work/failure.txt" "duration_s = 1e+18"
    ;;
  *)
    echo "unknown case $case_name"; exit 2 ;;
esac
echo "ok $case_name"
