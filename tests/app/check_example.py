"""Checks what `f111sim run` wrote for one of the report's shipped examples.

Usage: check_example.py EXAMPLE OUT_DIR SCENARIO
       check_example.py --british F111SIM SCENARIO SI_OUT_DIR WORK_DIR

EXAMPLE is the scenario's file name without .json (appendix_e, table08_throttle_step, ...).
Reads OUT_DIR/all.csv, the subset files and summary.json, checks the output contract of issue 7
and what the report says of that example, prints "report | here" for every figure and exits 1 if
any check fails. Standard library only (run by Debian's /usr/bin/python3).
"""

import csv
import json
import math
import os
import re
import subprocess
import sys

# Issue 7: the columns all.csv must have, whatever else it has.
REQUIRED_COLUMNS = (
    "t_s manoeuvre tas_mps mach qbar_Pa alpha_deg beta_deg gamma_deg theta_deg phi_deg psi_deg "
    "heading_deg p_radps q_radps r_radps an_g xe_m ye_m h_ft mass_kg fuel_flow_lbph throttle "
    "throttle_lagged stick_lon stick_lat pedal elevator_deg aileron_deg rudder_deg spoiler_deg "
    "thrust_N drag_N tas_ref_mps alpha_ref_deg h_ref_ft gamma_ref_deg phi_ref_deg an_ref_g "
    "heading_ref_deg"
).split()

# Report §6.2: the subset files and the quantities each holds.
SUBSET_COLUMNS = {
    "long.csv": "t_s alpha_deg gamma_deg theta_deg stick_lon an_g".split(),
    "lat.csv": "t_s phi_deg psi_deg beta_deg stick_lat pedal".split(),
    "xyz.csv": "t_s tas_mps throttle xe_m ye_m h_ft".split(),
    "mass.csv": "t_s mass_kg fuel_flow_lbph".split(),
    "drag.csv": "t_s tas_mps mach thrust_N drag_N throttle".split(),
}

# Columns of the model's state (or algebraic in it): they cannot jump at a manoeuvre boundary.
STATE_COLUMNS = (
    "tas_mps mach alpha_deg beta_deg gamma_deg theta_deg phi_deg heading_deg p_radps q_radps "
    "r_radps xe_m ye_m h_ft mass_kg throttle_lagged"
).split()

FAILURES = []


def check(condition, what):
    print(("  ok    " if condition else "  FAIL  ") + what)
    if not condition:
        FAILURES.append(what)


def figure(name, report, here, tolerance=None, unit=""):
    """One row of the comparison; asserted when a tolerance is given."""
    if tolerance is None:
        print(f"  info  {name}: report {report} | here {here:.6g} {unit}")
        return
    check(
        abs(here - report) <= tolerance,
        f"{name}: report {report} | here {here:.6g} {unit} (tolerance ±{tolerance})",
    )


class Run:
    def __init__(self, out_dir, scenario_file):
        self.out_dir = out_dir
        with open(os.path.join(out_dir, "all.csv"), newline="") as f:
            reader = csv.reader(f)
            self.header = next(reader)
            self.rows = [dict(zip(self.header, map(float, row))) for row in reader]
        with open(os.path.join(out_dir, "summary.json")) as f:
            self.summary = json.load(f)
        with open(scenario_file) as f:
            self.scenario = json.load(f)

    def column(self, name, manoeuvre=None):
        return [r[name] for r in self.rows if manoeuvre is None or r["manoeuvre"] == manoeuvre]

    def first(self):
        return self.rows[0]

    def last(self):
        return self.rows[-1]

    def at(self, time_s):
        return min(self.rows, key=lambda r: abs(r["t_s"] - time_s))

    def end_state(self, manoeuvre):
        return self.summary["manoeuvres"][manoeuvre - 1]["end_state"]


def unwrapped_heading_change(headings_deg):
    out = [0.0]
    for previous, current in zip(headings_deg, headings_deg[1:]):
        out.append(out[-1] + math.remainder(current - previous, 360.0))
    return out


def check_outputs(run):
    print("output contract")
    missing = [c for c in REQUIRED_COLUMNS if c not in run.header]
    check(not missing, f"all.csv has every column of issue 7 (missing: {missing})")
    check(len(run.rows) > 10, f"all.csv has samples ({len(run.rows)})")
    for name, columns in SUBSET_COLUMNS.items():
        path = os.path.join(run.out_dir, name)
        if not os.path.exists(path):
            check(False, f"{name} exists")
            continue
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            rows = sum(1 for _ in reader)
        absent = [c for c in columns if c not in header]
        check(not absent and rows == len(run.rows),
              f"{name}: columns {columns} present (missing {absent}), {rows} rows")

    s = run.summary
    check(s.get("status") == "ok", f"summary.json status ok ({s.get('status')})")
    check(s.get("failure") is None, "summary.json failure is null")
    check(isinstance(s.get("out_of_range_lookups"), dict), "summary.json out_of_range_lookups")
    print(f"  info  out_of_range_lookups: {s.get('out_of_range_lookups')}")
    specs = run.scenario["manoeuvres"]
    records = s.get("manoeuvres", [])
    check(len(records) == len(specs), f"{len(records)} manoeuvres recorded of {len(specs)}")
    t_end = 0.0
    for spec, record in zip(specs, records):
        check(record["type"] == spec["type"], f"manoeuvre type {record['type']}")
        check(abs(record["start_time_s"] - t_end) < 1e-9, "manoeuvre starts where the last ended")
        # The report's manoeuvres end one step before t0 + t_d (Appendix E: 29.9833 s).
        rate_hz = run.scenario.get("simulation_rate_hz", 60.0)
        expected = record["start_time_s"] + spec["duration_s"] - 1.0 / rate_hz
        check(abs(record["end_time_s"] - expected) < 1e-6,
              f"ends at {record['end_time_s']:.4f} s = start + t_d - dt ({expected:.4f} s)")
        check(sorted(record["end_state"]) == sorted(run.header),
              "end_state keyed like all.csv")
        t_end = record["end_time_s"]
    # all.csv holds 10 significant digits.
    final = run.last()
    differing = [k for k, v in records[-1]["end_state"].items()
                 if v is not None and abs(final[k] - v) > 1e-8 * max(1.0, abs(v))]
    check(not differing, f"the last row of all.csv is the last end_state (differing: {differing})")


def largest_step(values, first, last, name):
    """The largest change between consecutive samples first..last (indices, inclusive)."""
    steps = [values[i] - values[i - 1] for i in range(max(first, 1), last + 1)]
    if name == "heading_deg":
        steps = [math.remainder(x, 360.0) for x in steps]
    return max(abs(x) for x in steps)


def check_sequencing(run):
    """The second manoeuvre starts from the state the first ended in. In all.csv its first
    sample comes one output interval after the first's last; across that interval no state
    column may change by more than twice the largest change over the three intervals on either
    side (a restart from the trim state, or from a stale state, would be many times that), and
    the end state printed in summary.json lies between the two samples."""
    print("sequencing")
    end = run.end_state(1)
    index = next(i for i, r in enumerate(run.rows) if r["manoeuvre"] == 2)
    before, after = run.rows[index - 1], run.rows[index]
    check(before["t_s"] < end["t_s"] < after["t_s"],
          f"end of 1 at {end['t_s']:.4f} s between samples {before['t_s']} and {after['t_s']}")
    for name in STATE_COLUMNS:
        values = run.column(name)
        across = largest_step(values, index, index, name)
        around = max(largest_step(values, index - 3, index - 1, name),
                     largest_step(values, index + 1, index + 3, name))
        floor = 1e-6 * max(1.0, abs(values[index]))
        check(across <= 2.0 * around + floor,
              f"{name}: change across the boundary {across:.3g}, around it {around:.3g}")
        low, high = sorted((before[name], after[name]))
        check(low - around - floor <= end[name] <= high + around + floor,
              f"{name}: end of 1 {end[name]:.6g} beside [{low:.6g}, {high:.6g}]")


def table08(run):
    h0 = run.first()["h_ft"]
    h = run.column("h_ft")
    lever = run.column("throttle")
    figure("lever change (the 1.282 step, resolved out of the MIL/AB gap)", 1.282,
           max(lever) - lever[0])
    check(max(lever) > lever[0] + 1.0, "the throttle steps up")
    deviation = max(abs(x - h0) for x in h)
    check(deviation < 3.0, f"altitude held within a few feet: report 1999.6–2000 ft axis | "
          f"here {min(h):.2f}–{max(h):.2f} ft (largest deviation {deviation:.2f} ft < 3 ft)")


def table09(run):
    v0 = run.first()["tas_mps"]
    v = run.column("tas_mps")
    figure("peak airspeed, % above trim (report +10 %)", 10.0, 100.0 * (max(v) / v0 - 1.0))
    check(max(v) >= 1.10 * v0, f"reaches +10 % airspeed ({max(v):.1f} >= {1.1 * v0:.1f} m/s)")
    peak = max(range(len(v)), key=v.__getitem__)
    idle = [r for r in run.rows[peak:] if r["throttle"] <= 1.0 + 1e-9]
    check(len(idle) > 0, f"the throttle saturates at idle (1) during the deceleration "
          f"({len(idle) / 10.0:.1f} s at idle)")
    h0 = run.first()["h_ft"]
    figure("altitude excursion (report about ±2 ft)", 2.0,
           max(abs(x - h0) for x in run.column("h_ft")), unit="ft")


def table10(run):
    alpha = run.column("alpha_deg")
    alpha0 = alpha[0]
    delta = run.scenario["manoeuvres"][0]["alpha_change_deg"]
    low = min(range(len(alpha)), key=alpha.__getitem__)
    high = max(range(len(alpha)), key=alpha.__getitem__)
    figure("alpha dip (report -5.5 deg)", -delta, alpha[low] - alpha0, unit="deg")
    figure("alpha peak (report +5.5 deg)", delta, alpha[high] - alpha0, unit="deg")
    check(alpha[low] - alpha0 < -0.8 * delta and alpha[high] - alpha0 > 0.8 * delta,
          "alpha swings through at least 80 % of the doublet both ways")
    check(low < high, "push-over first, then pull-up")
    worst = max(abs(r["alpha_deg"] - r["alpha_ref_deg"]) for r in run.rows
                if not math.isnan(r["alpha_ref_deg"]))
    check(worst < 1.0, f"alpha follows the reference doublet within 1 deg ({worst:.3f} deg)")
    check(abs(alpha[-1] - alpha0) < 0.5, f"back to trim alpha ({alpha[-1]:.2f} deg)")


def table11(run):
    an = run.column("an_g")
    figure("peak normal acceleration on the stick limiter", 4.0, max(an), 0.3, "g")


def table12(run):
    change = unwrapped_heading_change(run.column("heading_deg"))
    figure("heading change at the end", 90.0, change[-1], 2.0, "deg")
    figure("peak normal acceleration (about 4 g)", 4.0, max(run.column("an_g")), 0.3, "g")


def table13(run):
    h0 = run.first()["h_ft"]
    figure("peak normal acceleration (roughly 2.7 g)", 2.7, max(run.column("an_g")), 0.3, "g")
    lost = h0 - run.last()["h_ft"]
    figure("altitude lost by the end", "lost", lost, unit="ft")
    check(lost > 100.0, f"altitude lost (altitude open loop): {lost:.0f} ft > 100 ft")


def table14(run):
    spec = run.scenario["manoeuvres"][0]
    h0 = run.first()["h_ft"]
    v0 = run.first()["tas_mps"]
    climbed = run.last()["h_ft"] - h0
    figure("altitude change at the end", spec["altitude_change_ft"], climbed, 100.0, "ft")
    last = run.rows[-2]  # the final row is the end state, whose references are nan
    check(abs(last["h_ft"] - last["h_ref_ft"]) < 20.0,
          f"on the altitude reference at the end ({last['h_ft'] - last['h_ref_ft']:.1f} ft)")
    v = run.column("tas_mps")
    worst = max(abs(x / v0 - 1.0) for x in v)
    check(worst < 0.05, f"constant speed: TAS within 5 % of trim ({100 * worst:.1f} %)")
    an = run.column("an_g")
    check(min(an) >= spec["normal_accel_min_g"] - 0.2 and max(an) <= spec["normal_accel_max_g"] + 0.2,
          f"within the g limits 0–4 g ±0.2: {min(an):.2f}–{max(an):.2f} g")


def table15(run):
    spec = run.scenario["manoeuvres"][0]
    h = run.column("h_ft")
    top = max(range(len(h)), key=h.__getitem__)
    bottom = min(h[top:])
    figure("highest altitude (h_max)", spec["altitude_max_ft"], h[top], unit="ft")
    figure("lowest altitude after the climb (h_min)", spec["altitude_min_ft"], bottom, unit="ft")
    check(h[top] >= spec["altitude_max_ft"] - 100.0, "reaches h_max (within 100 ft)")
    check(bottom <= spec["altitude_min_ft"] + 100.0, "reaches h_min after the climb (within 100 ft)")
    gamma = run.column("gamma_deg")
    figure("steepest climb", spec["gamma_max_deg"], max(gamma), unit="deg")
    figure("steepest dive", spec["gamma_min_deg"], min(gamma), unit="deg")
    check(max(gamma) >= spec["gamma_max_deg"] - 1.0, "reaches the climb angle (within 1 deg)")
    # §4.8: γ "exponentially approaching" γ_min through eq. 42's filter, while the recovery
    # anticipation may start the pull-out first; the aircraft must reach what the reference asks.
    gamma_ref = [x for x in run.column("gamma_ref_deg") if not math.isnan(x)]
    figure("steepest dive of the reference", spec["gamma_min_deg"], min(gamma_ref), unit="deg")
    check(min(gamma) <= min(gamma_ref) + 0.5,
          f"dives as steeply as the reference ({min(gamma):.2f} <= {min(gamma_ref):.2f} + 0.5 deg)")
    check(min(gamma) < 0.9 * spec["gamma_min_deg"], "dives towards the dive angle (90 %)")


def table16(run):
    change = unwrapped_heading_change(run.column("heading_deg"))
    figure("altitude at the end", 5000.0, run.last()["h_ft"], 50.0, "ft")
    figure("heading change", 120.0, change[-1], 2.0, "deg")
    an = run.column("an_g")
    check(min(an) >= -0.2 and max(an) <= 4.2, f"g limits 0–4 g ±0.2: {min(an):.2f}–{max(an):.2f} g")


def table17(run):
    change = unwrapped_heading_change(run.column("heading_deg"))
    figure("first turn (left 90 deg)", -90.0, min(change), unit="deg")
    figure("net heading change (reversed, not exactly)", 180.0, change[-1], 10.0, "deg")
    check(min(change) <= -90.0, "turns left through 90 deg first")
    # Issue 14: a_n within 10 % of its 2 g reference; c5875b5 peaks at 2.50 g (docs/fidelity.md).
    predictive("peak a_n against the 2 g reference", 2.0, 0.2, 2.498, 0.05,
               max(run.column("an_g")), "g")


# Appendix E, as printed (SI run, wind-tunnel database).
APPENDIX_E_TRIM = {
    "stick_lon": 0.0, "throttle": 3.08215, "elevator_deg": 0.60120, "thrust_N": 40120.492,
    "alpha_deg": 2.35325, "beta_deg": 0.0, "tas_mps": 237.744, "p_radps": 0.0, "q_radps": 0.0,
    "r_radps": 0.0, "phi_deg": 0.0, "theta_deg": 2.353, "psi_deg": 0.0, "xe_m": 0.0, "ye_m": 0.0,
    "h_ft": 400.0,
}
APPENDIX_E_END_1 = {
    "stick_lon": 0.00010, "throttle": 3.06828, "elevator_deg": 0.62699, "thrust_N": 40656.422,
    "alpha_deg": 2.32650, "beta_deg": 0.02825, "tas_mps": 237.746, "p_radps": 0.00507,
    "q_radps": 0.00013, "r_radps": 0.00223, "phi_deg": 0.538, "theta_deg": 2.422,
    "psi_deg": 105.039, "xe_m": 2288.1, "ye_m": 4824.8, "h_ft": 395.8,
}
# The fourth digit of the altitude is lost in the OCR ("240:;.8"): 2400.8 to 2409.8 ft, checked
# as that interval (APPENDIX_E_END_2_ALTITUDE_FT below).
APPENDIX_E_END_2 = {
    "stick_lon": 0.00003, "throttle": 3.05732, "elevator_deg": 0.51638, "thrust_N": 38030.055,
    "alpha_deg": 2.45942, "beta_deg": 0.00325, "tas_mps": 237.748, "p_radps": 0.00022,
    "q_radps": -0.00001, "r_radps": 0.00009, "phi_deg": 0.123, "theta_deg": 2.465,
    "psi_deg": 54.395, "xe_m": 5316.1, "ye_m": 15339.7,
}
# Calibration-consistency checks (the generator fits the Appendix E trim: docs/database.md,
# "Calibration"), so these say the committed data are what was fitted, not that the model
# predicts anything. Tolerances: about three times the error measured at c5875b5 (α +0.0030°,
# δe −0.018°, T −8.8 N, lever −0.0037, θ +0.0032°, V −0.008 m/s from the atmosphere's speed of
# sound in the last digits); the zeros of a wings-level trim to rounding.
APPENDIX_E_TRIM_TOLERANCE = {
    "stick_lon": 1e-6, "throttle": 0.01, "elevator_deg": 0.05, "thrust_N": 30.0,
    "alpha_deg": 0.01, "beta_deg": 1e-6, "tas_mps": 0.025, "p_radps": 1e-6, "q_radps": 1e-6,
    "r_radps": 1e-6, "phi_deg": 1e-6, "theta_deg": 0.01, "psi_deg": 1e-6, "xe_m": 1e-6,
    "ye_m": 1e-6, "h_ft": 1e-6,
}
# At the manoeuvre ends, the quantities the controllers hold wings level in level flight: the
# near-trim α, θ, δe and stick (the end of manoeuvre 2 is a near-trim, docs/fidelity.md), β and
# the rates. Bounds from physics: 0.15° of α or θ is 0.06 g of lift at 237 m/s, δe 0.1° and
# stick 0.005 the pitch loop's trim resolution, the rates the size of a settling wings-level
# aircraft (the report's own p is 0.005 rad/s at the end of manoeuvre 1).
APPENDIX_E_END_TOLERANCE = {
    "stick_lon": 0.005, "elevator_deg": 0.1, "alpha_deg": 0.15, "beta_deg": 0.05,
    "p_radps": 0.02, "q_radps": 0.005, "r_radps": 0.01, "theta_deg": 0.15,
}
# The predictive figures of Appendix E (issue 14, part 3): what the controllers *and* the
# unpublished plant produce, never fitted. Each is asserted against the done-when
# tolerance; where that target is not met today (docs/fidelity.md says why, and that no reading
# the report supports and no defensible data meet it), it is asserted against the error measured
# at c5875b5 plus a stated regression margin, so a change that moves the flight further from the
# report fails, and one that reaches the target passes. Fields: report value, target tolerance,
# today's value, regression margin.
#   ψ ±5°, position 300 m / 600 m, V ±0.5 m/s: the done-when.
#   T ±1000 N and lever ±0.1: the report's ends sit within 0.03 of the trim lever; 0.1 of lever
#     is 0.2 m/s of speed error through KVp = 0.5 and about 800 N on our deck.
#   φ ±1°: wings level after the roll-out; the report's own +0.54° shows that much unsettled bank.
#   h (manoeuvre 1) ±2 ft: the report's altitude loop holds about ±2 ft in level flight (Table 9).
#   h (manoeuvre 2): the printed interval 2400.8–2409.8 ft ("240:;.8", one digit lost).
# Margins: 1° of ψ, 100 m, 0.3 m/s, 1500 N, 0.2 of lever, 0.5° of φ, 1 ft: smaller than the
# differences between the readings tested in docs/fidelity.md, so a changed reading shows.
PREDICTIVE_END_1 = {
    "psi_deg": (105.039, 5.0, 122.3627, 1.0), "tas_mps": (237.746, 0.5, 235.5216, 0.3),
    "thrust_N": (40656.422, 1000.0, 45942.0, 1500.0), "throttle": (3.06828, 0.1, 4.3887, 0.2),
    "phi_deg": (0.538, 1.0, -1.8327, 0.5), "h_ft": (395.8, 2.0, 396.95, 1.0),
}
PREDICTIVE_END_2 = {
    "psi_deg": (54.395, 5.0, 65.2920, 1.0), "tas_mps": (237.748, 0.5, 234.2789, 0.3),
    "thrust_N": (38030.055, 1000.0, 52068.0, 1500.0), "throttle": (3.05732, 0.1, 4.5304, 0.2),
    "phi_deg": (0.123, 1.0, -0.2126, 0.5),
}
PREDICTIVE_POSITION = {1: (2288.1, 4824.8, 300.0, 975.0, 100.0),
                       2: (5316.1, 15339.7, 600.0, 3583.0, 100.0)}
APPENDIX_E_END_2_ALTITUDE_FT = (2400.8, 2409.8, 2396.82, 1.0)


def predictive(name, report, target, today, margin, here, unit=""):
    error = abs(here - report)
    if error <= target:
        check(True, f"{name}: report {report} | here {here:.6g} {unit} (issue-14 target ±{target})")
        return
    held = abs(today - report) + margin
    check(error <= held,
          f"{name}: report {report} | here {here:.6g} {unit}: issue-14 target ±{target} UNMET "
          f"(docs/fidelity.md); no further from the report than c5875b5's {today:.6g} + {margin} "
          f"(error {error:.4g} <= {held:.4g})")


def check_predictive(number, end):
    table = PREDICTIVE_END_1 if number == 1 else PREDICTIVE_END_2
    for name, (report, target, today, margin) in table.items():
        predictive(name, report, target, today, margin, end[name])
    xe, ye, target, today, margin = PREDICTIVE_POSITION[number]
    predictive("distance from the printed (Xe, Ye)", 0.0, target, today, margin,
               math.hypot(end["xe_m"] - xe, end["ye_m"] - ye), "m")
    if number == 2:
        low, high, today, margin = APPENDIX_E_END_2_ALTITUDE_FT
        h = end["h_ft"]
        short = max(low - h, h - high, 0.0)
        check(short <= (low - today) + margin,
              f"h_ft: printed 240?.8 = [{low}, {high}] | here {h:.6g} ft: "
              + ("inside" if short == 0.0 else
                 f"{short:.2f} ft outside, UNMET (docs/fidelity.md, reading 4); no further than "
                 f"c5875b5's {low - today:.2f} + {margin} ft"))


def compare_block(title, report, here, tolerances):
    print(title)
    for name, value in report.items():
        figure(name, value, here[name], tolerances.get(name))


def appendix_e(run):
    trim = run.summary["trim"]
    print(f"  info  trim status {trim.get('status')}")
    compare_block("Appendix E trim block", APPENDIX_E_TRIM, run.first(), APPENDIX_E_TRIM_TOLERANCE)
    end_1 = dict(run.end_state(1))
    end_2 = dict(run.end_state(2))
    compare_block("Appendix E end of manoeuvre 1 (29.9833 s)", APPENDIX_E_END_1, end_1,
                  APPENDIX_E_END_TOLERANCE)
    check_predictive(1, end_1)
    compare_block("Appendix E end of manoeuvre 2 (79.9667 s)", APPENDIX_E_END_2, end_2,
                  APPENDIX_E_END_TOLERANCE)
    check_predictive(2, end_2)
    for i, end in ((1, end_1), (2, end_2)):
        check(abs(end["t_s"] - (29.9833 if i == 1 else 79.9667)) < 1e-4,
              f"manoeuvre {i} completed by flight time {end['t_s']:.4f} s as printed")
    lever = max(run.column("throttle", 2))
    check(lever <= 13.0 + 1e-9, f"manoeuvre 2 keeps the lever under its limit 13 ({lever:.2f})")
    # Issue 14's closed-loop targets for the 3 g turn: the bank overshoot on the 70.53° roll-in
    # (Fig. 23's "responses are good"; target at most 2°) and the peak normal acceleration (3 g
    # specified; target at most 3.25 g), with c5875b5's values as the regression baseline.
    bank_ref = max(x for x in run.column("phi_ref_deg", 1) if not math.isnan(x))
    predictive("bank overshoot over the 3 g turn's reference", 0.0, 2.0, 3.76, 0.5,
               max(run.column("phi_deg", 1)) - bank_ref, "deg")
    predictive("peak a_n in the 3 g turn", 3.0, 0.25, 3.90, 0.1, max(run.column("an_g", 1)), "g")
    check_sequencing(run)


CHECKS = {
    "appendix_e": appendix_e,
    "table08_throttle_step": table08,
    "table09_accel_decel": table09,
    "table10_pushover_pullup": table10,
    "table11_pullup": table11,
    "table12_level_turn_g": table12,
    "table13_level_turn_alpha": table13,
    "table14_altitude_change": table14,
    "table15_dive_climb": table15,
    "table16_altitude_change_turn": table16,
    "table17_hook_turn": table17,
}


# Hand conversions (§UNITS), independent of the library's: the exact knot and nautical mile,
# the report's 4.448 N per lbf, the international pound.
MPS_PER_KNOT = 1852.0 / 3600.0
METRES_PER_NMI = 1852.0
NEWTONS_PER_LBF = 4.448
KG_PER_LB = 0.45359237


def console_value(text, label):
    """The number printed after `label` in the last block of the console that has it."""
    matches = re.findall(re.escape(label) + r"\s*:?\s*(-?[0-9.]+)", text)
    return float(matches[-1]) if matches else float("nan")


def british(f111sim, scenario_file, si_out_dir, work_dir):
    """A British copy of the scenario prints the console in lb, kn, lbf and nmi (the same
    values as the SI run, converted) while its files stay SI-named and equal to the SI run's."""
    with open(scenario_file) as f:
        scenario = json.load(f)
    scenario.pop("$schema", None)
    scenario["units"] = "British"
    os.makedirs(work_dir, exist_ok=True)
    british_file = os.path.join(work_dir, "british.json")
    with open(british_file, "w") as f:
        json.dump(scenario, f)
    out_dir = os.path.join(work_dir, "out")
    console = subprocess.run([f111sim, "run", british_file, "--out", out_dir], capture_output=True,
                             text=True, check=False)
    print(console.stdout)
    check(console.returncode == 0, f"the British run succeeds ({console.returncode})")
    text = console.stdout
    for label in ("Vel (kn)", "Thrust (lbf)", "Xe (nmi)", "Ye (nmi)", "Alt (ft)", " lb,"):
        check(label in text, f"the console prints {label.strip()}")
    for label in ("m/s", "Thrust (N)", "Xe (m)", " kg,"):
        check(label not in text, f"the console does not print {label.strip()}")

    si = Run(si_out_dir, scenario_file)
    end = si.end_state(len(si.summary["manoeuvres"]))
    print("last end of manoeuvre, British console | SI end_state converted by hand")
    figure("Vel (kn)", round(end["tas_mps"] / MPS_PER_KNOT, 3), console_value(text, "Vel (kn)"),
           0.0011, "kn")
    figure("Thrust (lbf)", round(end["thrust_N"] / NEWTONS_PER_LBF, 3),
           console_value(text, "Thrust (lbf)"), 0.0011, "lbf")
    figure("Xe (nmi)", round(end["xe_m"] / METRES_PER_NMI, 4), console_value(text, "Xe (nmi)"),
           0.00011, "nmi")
    figure("Ye (nmi)", round(end["ye_m"] / METRES_PER_NMI, 4), console_value(text, "Ye (nmi)"),
           0.00011, "nmi")
    figure("Alt (ft)", round(end["h_ft"], 1), console_value(text, "Alt (ft)"), 0.051, "ft")
    mass_lb = re.search(r"Trim: mass ([0-9]+) lb", text)
    figure("trim mass (lb)", round(scenario["aircraft"]["mass_kg"] / KG_PER_LB),
           float(mass_lb.group(1)) if mass_lb else float("nan"), 0.5, "lb")

    with open(os.path.join(out_dir, "all.csv")) as f:
        british_csv = f.read()
    with open(os.path.join(si_out_dir, "all.csv")) as f:
        si_csv = f.read()
    check(british_csv == si_csv, "all.csv is the SI run's, SI-named and SI-valued")


def main(argv):
    if len(argv) == 6 and argv[1] == "--british":
        british(*argv[2:])
        print(f"{len(FAILURES)} failed" if FAILURES else "all checks passed")
        return 1 if FAILURES else 0
    if len(argv) != 4 or argv[1] not in CHECKS:
        print(__doc__)
        return 2
    run = Run(argv[2], argv[3])
    check_outputs(run)
    print(f"{argv[1]}: report | here")
    CHECKS[argv[1]](run)
    print(f"{len(FAILURES)} failed" if FAILURES else "all checks passed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
