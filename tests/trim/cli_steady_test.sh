#!/usr/bin/env bash
# The command-line contract of the general trim and of `f111sim linearize`
# (docs/trim.md, docs/linearize.md): exit statuses, JSON keys, numbers.
#   cli_steady_test.sh <f111sim binary> <case>
set -uo pipefail
source "$(dirname "$0")/../support/cli_helpers.sh"
start_cli_test "$@"
cond=(--mass-kg 30000 --sweep-deg 26 --mach 0.7 --altitude-ft 10000)

case "$case_name" in
  trim_turn_3g)
    run_expect 0 trim --turn-g 3 "${cond[@]}" --json
    python3 - "$out" <<'PY' || exit 1
import json, math, sys
d = json.load(open(sys.argv[1]))
for k in ["phi_deg", "an_g", "p_radps", "q_radps", "r_radps", "gamma_deg", "aileron_deg",
          "rudder_deg", "stick_lat", "pedal", "alpha_deg", "elevator_deg", "throttle"]:
    assert k in d, k
assert d["converged"], d["message"]
assert abs(d["phi_deg"] - math.degrees(math.acos(1 / 3))) < 0.5, d["phi_deg"]
assert abs(d["an_g"] - 3.0) < 0.03, d["an_g"]
assert d["max_residual"] < 1e-8, d["max_residual"]
assert abs(d["residuals"]["side_force_g"]) < 1e-9, d["residuals"]
PY
    ;;
  trim_turn_text)
    run_expect 0 trim --bank-deg 60 "${cond[@]}"
    expect_in "$out" "Turn rate (deg/s)"
    expect_in "$out" "Phi (deg)       60.000"
    expect_in "$out" "Lateral Stick"
    ;;
  trim_pullup_2g)
    run_expect 0 trim --pullup-g 2 "${cond[@]}" --json
    python3 - "$out" <<'PY' || exit 1
import json, sys
d = json.load(open(sys.argv[1]))
assert d["converged"], d["message"]
assert abs(d["an_g"] - 2.0) < 1e-6, d["an_g"]
assert abs(d["q_radps"] - 9.807 / d["tas_mps"]) < 1e-9, d["q_radps"]
assert abs(d["phi_deg"]) < 1e-9 and abs(d["stick_lat"]) < 1e-9
PY
    ;;
  trim_sideslip_5)
    run_expect 0 trim --sideslip-deg 5 "${cond[@]}" --full
    expect_in "$out" "Beta (deg)     5.00000"
    expect_in "$out" "Steady-motion residuals"
    expect_in "$out" "Pedal"
    ;;
  trim_climb)
    run_expect 0 trim --gamma-deg 5 "${cond[@]}" --json
    expect_in "$out" '"gamma_deg": 5.0'
    ;;
  trim_pedal_limit)
    run_expect 2 trim --sideslip-deg 15 --mass-kg 30000 --sweep-deg 26 --mach 0.4 --altitude-ft 10000
    expect_in "$err" "pedal limit"
    expect_in "$err" "range ±1"
    ;;
  trim_two_motions)
    run_expect 2 trim --turn-g 2 --sideslip-deg 3 "${cond[@]}"
    expect_in "$err" "excludes"
    ;;
  trim_bank_out_of_range)
    run_expect 2 trim --bank-deg 88 "${cond[@]}"
    expect_in "$err" "bank 88 deg is outside -85 to 85 deg"
    ;;
  linearize_json)
    run_expect 0 linearize --turn-g 3 "${cond[@]}" --json
    python3 - "$out" <<'PY' || exit 1
import json, sys
d = json.load(open(sys.argv[1]))
for k in ["A", "B", "C", "D", "states", "inputs", "outputs", "modes", "flying_qualities", "trim"]:
    assert k in d, k
A = d["A"]
n = len(A)
assert n == len(d["states"]) and all(len(r) == n for r in A)
assert len(d["B"]) == n and len(d["B"][0]) == len(d["inputs"])
assert len(d["C"]) == len(d["outputs"]) == 8 and len(d["C"][0]) == n
assert [o["name"] for o in d["outputs"]][0] == "an_g"
names = [m["name"] for m in d["modes"]]
assert names == ["short_period", "phugoid", "dutch_roll", "roll", "spiral"], names
norm = max(sum(abs(v) for v in row) for row in A)

def smallest_pivot(lam):
    # LU with partial pivoting of A - lam I: one pivot vanishes at an eigenvalue.
    m = [[complex(A[i][j]) - (lam if i == j else 0) for j in range(n)] for i in range(n)]
    pivots = []
    for k in range(n):
        p = max(range(k, n), key=lambda i: abs(m[i][k]))
        m[k], m[p] = m[p], m[k]
        pivots.append(abs(m[k][k]))
        if pivots[-1] == 0:
            return 0.0
        for i in range(k + 1, n):
            f = m[i][k] / m[k][k]
            for j in range(k, n):
                m[i][j] -= f * m[k][j]
    return min(pivots)

for m in d["modes"]:
    assert m["found"], m
    for k in ["real", "imag", "wn_radps", "zeta", "period_s", "time_to_half_or_double_s"]:
        assert k in m, (m["name"], k)
    assert smallest_pivot(complex(m["real"], m["imag"])) < 1e-10 * max(1.0, norm), m
    # ...and only there: a point off the spectrum leaves every pivot finite.
    assert smallest_pivot(complex(m["real"] + 0.05, m["imag"])) > 1e-6, m
fq = d["flying_qualities"]
assert fq["class"] == "IV" and fq["category"] == "A" and fq["cap_per_g_s2"] > 0
assert all("MIL-F-8785C" in c["source"] for c in fq["checks"])
assert {c["criterion"] for c in fq["checks"]} >= {"control_anticipation_parameter",
    "short_period_damping", "dutch_roll_damping", "roll_time_constant", "spiral_time_to_double"}
PY
    ;;
  linearize_text)
    run_expect 0 linearize "${cond[@]}" --states longitudinal --category C
    expect_in "$out" "A (5 x 5)"
    expect_in "$out" "short_period"
    expect_in "$out" "dutch_roll   not in this model"
    expect_in "$out" "Category C"
    expect_in "$out" "Table IV"
    ;;
  linearize_bad_states)
    run_expect 2 linearize "${cond[@]}" --states everything
    expect_in "$err" "everything"
    ;;
  linearize_untrimmable)
    run_expect 2 linearize --turn-g 6 "${cond[@]}"
    expect_in "$err" "lift limit"
    ;;
  *)
    echo "unknown case $case_name"; exit 1
    ;;
esac
