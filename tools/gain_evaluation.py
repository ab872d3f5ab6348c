#!/usr/bin/env python3
"""Evaluates controller gain schedules against issue 26's "Done when" targets.

Usage:
  gain_evaluation.py --app PATH/TO/f111sim --data-dir DATA --gains report [--gains tuned ...]
                     --work DIR [--json OUT.json] [--markdown OUT.md] [--check GAINS]
                     [--jobs N] [--quick] [--gains-via flag|scenario]

For every --gains value G it flies the battery with `f111sim run CASE.json --out DIR --gains G`
(G = "none": no flag, today's binary; --gains-via scenario: "controller_gains": G in the
scenario instead) and prints, case by case and metric by metric, the value, the target and
PASS/FAIL for each schedule side by side, then "N of M targets met" per schedule.

The battery (docs/gain_evaluation.md says what and why):
  1. Appendix E (DATA/scenarios/appendix_e.json): the 3 g turn's bank overshoot, peak a_n and
     speed error, manoeuvre 2's speed error;
  2. the report's ten examples (DATA/scenarios/table08...table17), each against what the
     report says of it;
  3. HELD_OUT_CONDITIONS (below): a 60 deg bank level turn, a level turn by normal
     acceleration (3 g or the most the condition trims in a steady turn), +-5 % speed changes and
     +-2000 ft altitude changes at each. Speed and altitude errors are judged against the report
     schedule's at the same case, so that schedule ("report", or "none" = today's binary) is
     flown too when --check names another.

--quick flies only parts 1 and 2. --check G exits 1 unless G meets every target. Every number
comes from a flown run; a run that fails is a FAIL row carrying summary.json's failure reason.
Debian's /usr/bin/python3 with numpy.
"""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

# --------------------------------------------------------------------------------------------
# Held-out conditions: wind-tunnel database, spread over the sweep, Mach, altitude and mass
# ranges of issue 26 (sweep 16-72.5 deg, M 0.4-0.95, 0-30 kft, 25-35 t). Each was checked with
# `f111sim trim`, as the script checks again before flying (settle_condition): it trims in
# level flight and in the steady 60 deg bank with the lever inside LEVER_MARGIN, and has the
# lift for LIFT_MARGIN_G more than that bank's 2 g. Where the first choice did not, a nearby
# condition replaced it: 26/0.45/8 kft/33 t, 35/0.55/28 kft, 45/0.6/18 kft, 50/0.7/30 kft,
# 55/0.85/22 kft, 60/0.9/27 kft, 72.5/0.95/20 kft (lift limit or not enough thrust in the
# 60 deg bank), 16/0.4/3 kft and 40/0.4/1.5 kft (lever within 0.7 of idle), 16/0.55/12 kft and
# 20/0.6/20 kft (no lift for 2.5 g).
# (id, sweep deg, Mach, altitude ft, mass kg)
# --------------------------------------------------------------------------------------------
HELD_OUT_CONDITIONS = [
    ("H01", 16.0, 0.45, 3000.0, 25000.0),
    ("H02", 16.0, 0.60, 12000.0, 30000.0),
    ("H03", 16.0, 0.70, 5000.0, 35000.0),
    ("H04", 20.0, 0.65, 20000.0, 27000.0),
    ("H05", 26.0, 0.60, 5000.0, 33000.0),
    ("H06", 26.0, 0.80, 25000.0, 28000.0),
    ("H07", 30.0, 0.65, 500.0, 31000.0),
    ("H08", 35.0, 0.85, 15000.0, 29000.0),
    ("H09", 35.0, 0.75, 26000.0, 25000.0),
    ("H10", 40.0, 0.75, 10000.0, 34000.0),
    ("H11", 40.0, 0.45, 2500.0, 25000.0),
    ("H12", 45.0, 0.90, 5000.0, 25500.0),
    ("H13", 45.0, 0.70, 15000.0, 32000.0),
    ("H14", 50.0, 0.80, 28000.0, 25000.0),
    ("H15", 50.0, 0.95, 12000.0, 30500.0),
    ("H16", 55.0, 0.55, 6000.0, 28500.0),
    ("H17", 55.0, 0.75, 16000.0, 33000.0),
    ("H18", 60.0, 0.80, 20000.0, 27000.0),
    ("H19", 60.0, 0.65, 2500.0, 35000.0),
    ("H20", 65.0, 0.80, 14000.0, 29500.0),
    ("H21", 65.0, 0.95, 500.0, 31500.0),
    ("H22", 72.5, 0.85, 8000.0, 27000.0),
    ("H23", 72.5, 0.95, 10000.0, 32000.0),
    ("H24", 72.5, 0.75, 3000.0, 25000.0),
]
HELD_OUT_DATABASE = "windtunnel"
# A condition that does not trim is replaced by the first of these neighbours that does
# (Mach and altitude offsets, clipped to the ranges above); both are reported.
NEIGHBOUR_OFFSETS = [(0.05, 0.0), (-0.05, 0.0), (0.0, -3000.0), (0.1, 0.0), (0.05, -3000.0)]
MACH_RANGE = (0.4, 0.95)
ALTITUDE_RANGE_FT = (500.0, 30000.0)

# The held-out manoeuvres. A descent is flown only where it ends at least this high.
BANK_DEG = 60.0
HELD_BANK_S = 20.0            # bank held >= 15 s; the limit cycle is read over its last 8 s
LIMIT_CYCLE_WINDOW_S = 8.0
HELD_BANK_TOLERANCE_DEG = 0.05
TURN_G_CANDIDATES = (3.0, 2.75, 2.5, 2.25, 2.0)   # the highest that trims in a steady turn
SPEED_CHANGE_PCT = 5.0
ALTITUDE_CHANGE_FT = 2000.0
ALTITUDE_CHANGE_DELAY_S = 4.0
# The thrust-bound twin's lever step starts this long before the reference (the step takes
# at least 0.5 s, §4.3), and moves the lever by the whole range, clamped at idle or 15.
THROTTLE_STEP_LEAD_S = 0.5
THROTTLE_FULL_TRAVEL = 14.0
ALTITUDE_CHANGE_DURATION_S = 60.0  # long enough for the reference to end within 6 ft of target
LOWEST_DESCENT_END_FT = 400.0
# A condition is used where the steady trims (level, the 60 deg bank, the g-turn) need a lever
# inside these bounds: above idle (1) so a deceleration is not idle-limited from the start, and
# below full burner (15) with room for the transients, so neither limit decides the result.
LEVER_MARGIN = (1.3, 12.0)
# ... and with the lift (CLmax) for this much more normal acceleration than the turn asks, room
# for the transients of a loop that is not perfect: past CLmax alpha runs away and leaves the
# tables (the run fails).
LIFT_MARGIN_G = 0.5


class Target:
    """A pass/fail rule. kind: "le" (<= a), "ge" (>= a), "range" (a..b), "rel" (<= a x the
    baseline schedule's value at the same case, or <= b absolute)."""

    def __init__(self, kind, a, b=None, unit=""):
        self.kind, self.a, self.b, self.unit = kind, a, b, unit

    def text(self, baseline=None):
        u = f" {self.unit}" if self.unit else ""
        if self.kind == "le":
            return f"<= {self.a:g}{u}"
        if self.kind == "ge":
            return f">= {self.a:g}{u}"
        if self.kind == "range":
            return f"{self.a:g}..{self.b:g}{u}"
        base = "" if baseline is None or not math.isfinite(baseline) else \
            f" (={self.a * baseline:.3g})"
        return f"<= {100 * self.a:g}% base{base} or {self.b:g}{u}"

    def passes(self, value, baseline=None):
        if value is None or not math.isfinite(value):
            return False
        if self.kind == "le":
            return value <= self.a
        if self.kind == "ge":
            return value >= self.a
        if self.kind == "range":
            return self.a <= value <= self.b
        relative = baseline is not None and math.isfinite(baseline) and value <= self.a * baseline
        return relative or value <= self.b


def le(x, unit=""):
    return Target("le", x, unit=unit)


def ge(x, unit=""):
    return Target("ge", x, unit=unit)


def within(lo, hi, unit=""):
    return Target("range", lo, hi, unit)


SPEED_REL = Target("rel", 0.40, 1.5, "m/s")
# An altitude change whose lever limit alone (thrust_bound) leaves more speed error than
# SPEED_REL's absolute target is thrust-limited (issue 26: the targets hold "where neither
# idle nor full thrust limits what a good loop could do"): its speed error is judged against
# that bound plus the absolute target instead.
THRUST_LIMITED_MARGIN_MPS = SPEED_REL.b
ALTITUDE_REL = Target("rel", 0.50, 60.0, "ft")


# --------------------------------------------------------------------------------------------
# Reading a run
# --------------------------------------------------------------------------------------------
class Run:
    """all.csv as numpy columns, summary.json, and the scenario flown."""

    def __init__(self, out_dir, scenario):
        self.scenario = scenario
        with open(os.path.join(out_dir, "summary.json")) as f:
            self.summary = json.load(f)
        with open(os.path.join(out_dir, "all.csv"), newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            rows = [[float(x) for x in row] for row in reader]
        data = np.array(rows, dtype=float).reshape(-1, len(header))
        self.cols = {name: data[:, i] for i, name in enumerate(header)}

    def __getitem__(self, name):
        return self.cols[name]

    def has(self, name):
        return name in self.cols

    def first(self, name):
        return float(self.cols[name][0])

    def last(self, name):
        return float(self.cols[name][-1])

    def mask(self, manoeuvre):
        return self.cols["manoeuvre"] == manoeuvre


def unwrapped_heading_change(heading_deg):
    steps = np.remainder(np.diff(heading_deg) + 180.0, 360.0) - 180.0
    return np.concatenate(([0.0], np.cumsum(steps)))


def finite_max(values):
    values = values[np.isfinite(values)]
    return float(values.max()) if values.size else float("nan")


def filled_reference(run, column, fallback):
    """A reference column with its nan samples filled, manoeuvre by manoeuvre: from the
    manoeuvre's own last finite sample (the end-state row that closes all.csv has nan
    references), or with `fallback` (the trim value) where the manoeuvre has none."""
    ref = run[column].copy()
    manoeuvre = run["manoeuvre"]
    for number in np.unique(manoeuvre):
        rows = np.flatnonzero(manoeuvre == number)
        finite = rows[np.isfinite(ref[rows])]
        if finite.size == 0:
            ref[rows] = fallback
            continue
        last = ref[finite[0]]
        for i in rows:
            if np.isfinite(ref[i]):
                last = ref[i]
            else:
                ref[i] = last
    return ref


def speed_error(run, select=None):
    """max |V - V_ref| over the selected samples (a nan reference: see filled_reference)."""
    error = np.abs(run["tas_mps"] - filled_reference(run, "tas_ref_mps", run.first("tas_mps")))
    return finite_max(error if select is None else error[select])


def altitude_error(run):
    """max |h - h_ref| (a nan reference: see filled_reference)."""
    ref = filled_reference(run, "h_ref_ft", run.first("h_ft"))
    return finite_max(np.abs(run["h_ft"] - ref))


def held_bank_window(run, bank_deg, delay_s, hold_s):
    """Samples of the held bank: where the bank reference is within HELD_BANK_TOLERANCE_DEG of
    phi_ss (its roll-in approaches phi_ss asymptotically), or, without such samples (a run that
    failed during the roll-in), the hold as scheduled from 2 s after the delay."""
    ref = run["phi_ref_deg"]
    held = np.isfinite(ref) & (np.abs(np.abs(ref) - bank_deg) < HELD_BANK_TOLERANCE_DEG)
    if held.any():
        return held
    t = run["t_s"]
    return (t >= delay_s + 2.0) & (t <= delay_s + hold_s)


# --------------------------------------------------------------------------------------------
# Metrics per case. Each returns {metric key: value}; CASE_TARGETS says what each must meet.
# --------------------------------------------------------------------------------------------
def appendix_e(run):
    m1, m2 = run.mask(1), run.mask(2)
    return {
        "bank_overshoot": finite_max(run["phi_deg"][m1]) - finite_max(run["phi_ref_deg"][m1]),
        "an_peak": finite_max(run["an_g"][m1]),
        "speed_error_1": speed_error(run, m1),
        "speed_error_2": speed_error(run, m2),
    }


def table08(run):
    return {"altitude_deviation": finite_max(np.abs(run["h_ft"] - run.first("h_ft")))}


def table09(run):
    v, lever = run["tas_mps"], run["throttle"]
    peak = int(np.nanargmax(v))
    return {
        "speed_peak_pct": 100.0 * (v[peak] / v[0] - 1.0),
        # "Lever back to <= 1.05" read as the lever position (1 = idle), not 1.05 x the trim
        # lever: §4.2 chose this example "to illustrate the result of throttle lever
        # saturation" -- "the velocity controller has driven the throttle lever position to its
        # minimum position" in the deceleration, then recovers. The lever scale runs 1 (idle)
        # to 15, so <= 1.05 is "at idle, within 0.05" (tests/app/check_example.py asks <= 1 for
        # today's run). The trim-ratio reading fails today's run (1.36 x trim at 80 s, the speed
        # still settling) and would make the "7 of 10" six; it is shown as information.
        "lever_min_after_peak": float(np.nanmin(lever[peak:])),
        "lever_end_over_trim": float(lever[-1] / lever[0]),
        "altitude_deviation": finite_max(np.abs(run["h_ft"] - run.first("h_ft"))),
    }


def table10(run):
    alpha = run["alpha_deg"] - run.first("alpha_deg")
    return {"alpha_dip": -float(np.nanmin(alpha)), "alpha_peak": float(np.nanmax(alpha))}


def table11(run):
    return {"an_peak": finite_max(run["an_g"])}


def table12(run):
    change = unwrapped_heading_change(run["heading_deg"])
    return {
        "heading_change": float(change[-1]),
        "an_peak": finite_max(run["an_g"]),
        "altitude_deviation": finite_max(np.abs(run["h_ft"] - run.first("h_ft"))),
    }


def table13(run):
    t = run["t_s"]
    window = (t >= 6.0) & (t <= 14.0)
    return {
        "an_median_6_14": float(np.median(run["an_g"][window])),
        "altitude_end_minus_start": run.last("h_ft") - run.first("h_ft"),
    }


def table14(run):
    return {
        "altitude_end": run.last("h_ft"),
        "an_min": float(np.nanmin(run["an_g"])),
        "an_max": finite_max(run["an_g"]),
        "speed_from_trim": finite_max(np.abs(run["tas_mps"] - run.first("tas_mps"))),
    }


def table15(run):
    h = run["h_ft"]
    top = int(np.nanargmax(h))
    return {
        "altitude_top": float(h[top]),
        "altitude_bottom_after_top": float(np.nanmin(h[top:])),
        "an_min": float(np.nanmin(run["an_g"])),
        "an_max": finite_max(run["an_g"]),
        "gamma_max": finite_max(run["gamma_deg"]),
        "gamma_min": float(np.nanmin(run["gamma_deg"])),
    }


def table16(run):
    change = unwrapped_heading_change(run["heading_deg"])
    return {
        "altitude_end": run.last("h_ft"),
        "heading_change": float(change[-1]),
        "an_max": finite_max(run["an_g"]),
    }


def table17(run):
    change = unwrapped_heading_change(run["heading_deg"])
    return {"heading_change": float(change[-1]), "an_max": finite_max(run["an_g"])}


def bank_turn(run):
    spec = run.scenario["manoeuvres"][0]
    bank = spec["bank_deg"]
    phi = run["phi_deg"]
    held = held_bank_window(run, bank, spec["delay_s"], spec["bank_duration_s"])
    t = run["t_s"]
    t_end = t[held].max()
    tail = held & (t >= t_end - LIMIT_CYCLE_WINDOW_S)
    # A hold shorter than the window (a run that ended early) has no limit-cycle figure.
    std = float(np.std(phi[tail])) if t_end - t[held].min() >= LIMIT_CYCLE_WINDOW_S \
        else float("nan")
    an_ref = run["an_ref_g"] if run.has("an_ref_g") else np.full_like(t, np.nan)
    lagged = run["an_g"] - np.where(np.isfinite(an_ref), an_ref,
                                    1.0 / math.cos(math.radians(bank)))
    return {
        "bank_overshoot": finite_max(phi) - bank,
        "phi_std_held": std,
        # "a_n <= reference + 0.25 g": the peak against the turn's own load factor, as
        # Appendix E's "a_n <= 3.2 g" for its 3 g turn (docs/gain_evaluation.md).
        "an_excess": finite_max(run["an_g"]) - 1.0 / math.cos(math.radians(bank)),
        "an_excess_instant": finite_max(lagged),
    }


def g_turn(run):
    g = run.scenario["manoeuvres"][0]["normal_accel_g"]
    an_ref = run["an_ref_g"] if run.has("an_ref_g") else np.full_like(run["an_g"], np.nan)
    lagged = run["an_g"] - np.where(np.isfinite(an_ref), an_ref, g)
    return {"an_excess": finite_max(run["an_g"]) - g, "an_excess_instant": finite_max(lagged)}


def speed_change(run):
    return {"speed_error": speed_error(run), "altitude_error": altitude_error(run)}


def thrust_bound(run):
    """The speed error the lever's own limit leaves in an altitude change (the case's
    "_bound" twin: the lever stepped to idle for a descent, to full afterburner for a climb,
    just before the altitude reference starts, then held): how far above the start speed the
    descent runs, or below it the climb falls. No throttle loop can do better with the same
    altitude loop, since any other lever history gives more thrust in a descent or less in a
    climb at every instant."""
    change = run.scenario["manoeuvres"][-1]["altitude_change_ft"]
    excess = run["tas_mps"] - run.first("tas_mps")
    return {"thrust_bound": finite_max(excess if change < 0 else -excess)}


def altitude_change(run):
    spec = run.scenario["manoeuvres"][0]
    change = spec["altitude_change_ft"]
    h = run["h_ft"]
    target = h[0] + change
    return {
        "speed_error": finite_max(np.abs(run["tas_mps"] - run.first("tas_mps"))),
        "altitude_tracking": altitude_error(run),
        "altitude_error_end": abs(float(h[-1]) - target),
        "altitude_overshoot": max(0.0, finite_max(math.copysign(1.0, change) * (h - target))),
    }


# metric key, label, target: the "Done when", case by case.
CASE_TARGETS = {
    "appendix_e": [
        ("bank_overshoot", "M1 bank overshoot (max phi - max phi_ref)", le(1.5, "deg")),
        ("an_peak", "M1 peak a_n", le(3.2, "g")),
        ("speed_error_1", "M1 max |V - V_ref|", le(0.5, "m/s")),
        ("speed_error_2", "M2 max |V - V_ref|", le(1.5, "m/s")),
    ],
    "table08_throttle_step": [
        ("altitude_deviation", "altitude within 5 ft", le(5.0, "ft")),
    ],
    "table09_accel_decel": [
        ("speed_peak_pct", "reaches +8 % speed", ge(8.0, "%")),
        ("lever_min_after_peak", "lever back to <= 1.05 (idle 1) after the peak", le(1.05)),
        ("lever_end_over_trim", "(info) lever at end / trim lever", None),
        ("altitude_deviation", "altitude within 10 ft", le(10.0, "ft")),
    ],
    "table10_pushover_pullup": [
        ("alpha_dip", "alpha dips 4.5 deg below trim", ge(4.5, "deg")),
        ("alpha_peak", "alpha peaks 4.5 deg above trim", ge(4.5, "deg")),
    ],
    "table11_pullup": [
        ("an_peak", "a_n peak", within(3.7, 4.3, "g")),
    ],
    "table12_level_turn_g": [
        ("heading_change", "heading change 90 +- 2", within(88.0, 92.0, "deg")),
        ("an_peak", "a_n peak", within(3.6, 4.4, "g")),
        ("altitude_deviation", "altitude within 50 ft", le(50.0, "ft")),
    ],
    "table13_level_turn_alpha": [
        ("an_median_6_14", "median a_n over 6-14 s", within(2.3, 3.1, "g")),
        ("altitude_end_minus_start", "ends below its start (h_end - h_0)", le(0.0, "ft")),
    ],
    "table14_altitude_change": [
        ("altitude_end", "ends 5000 +- 60 ft", within(4940.0, 5060.0, "ft")),
        ("an_min", "a_n min >= -0.25", ge(-0.25, "g")),
        ("an_max", "a_n max <= 4.25", le(4.25, "g")),
        ("speed_from_trim", "V within 3 m/s of trim", le(3.0, "m/s")),
    ],
    "table15_dive_climb": [
        ("altitude_top", "tops 25000 +- 600 ft", within(24400.0, 25600.0, "ft")),
        ("altitude_bottom_after_top", "bottoms 20000 +- 600 ft", within(19400.0, 20600.0, "ft")),
        ("an_min", "a_n min >= -0.3", ge(-0.3, "g")),
        ("an_max", "a_n max <= 4.3", le(4.3, "g")),
        ("gamma_max", "gamma reaches 18", ge(18.0, "deg")),
        ("gamma_min", "gamma reaches -23", le(-23.0, "deg")),
    ],
    "table16_altitude_change_turn": [
        ("altitude_end", "ends 5000 +- 60 ft", within(4940.0, 5060.0, "ft")),
        ("heading_change", "heading change 120 +- 3", within(117.0, 123.0, "deg")),
        ("an_max", "a_n max <= 4.25", le(4.25, "g")),
    ],
    "table17_hook_turn": [
        ("heading_change", "net heading change 180 +- 10", within(170.0, 190.0, "deg")),
        ("an_max", "a_n max <= 2.3", le(2.3, "g")),
    ],
    "bank60": [
        ("bank_overshoot", "bank overshoot (max phi - 60)", le(2.0, "deg")),
        ("phi_std_held", "phi std, last 8 s of the held bank", le(0.5, "deg")),
        ("an_excess", "peak a_n - 1/cos phi_ss", le(0.25, "g")),
        ("an_excess_instant", "(info) max of a_n - a_n,ref(t)", None),
    ],
    "gturn": [
        ("an_excess", "peak a_n - the turn's a_n", le(0.25, "g")),
        ("an_excess_instant", "(info) max of a_n - a_n,ref(t)", None),
    ],
    "speed": [
        ("speed_error", "max |V - V_ref|", SPEED_REL),
        ("altitude_error", "max |h - h_ref|", ALTITUDE_REL),
    ],
    "altitude_bound": [
        ("thrust_bound", "(info) speed error the lever's limit alone leaves", None),
    ],
    "speed_bound": [
        ("thrust_bound", "(info) speed error the lever's limit alone leaves", None),
    ],
    "altitude": [
        ("speed_error", "max |V - V_trim|", SPEED_REL),
        ("altitude_tracking", "max |h - h_ref|", ALTITUDE_REL),
        ("altitude_error_end", "|h_end - h_target|", ALTITUDE_REL),
        ("altitude_overshoot", "altitude overshoot", ALTITUDE_REL),
    ],
}

METRICS = {
    "appendix_e": appendix_e, "table08_throttle_step": table08, "table09_accel_decel": table09,
    "table10_pushover_pullup": table10, "table11_pullup": table11,
    "table12_level_turn_g": table12, "table13_level_turn_alpha": table13,
    "table14_altitude_change": table14, "table15_dive_climb": table15,
    "table16_altitude_change_turn": table16, "table17_hook_turn": table17,
    "bank60": bank_turn, "gturn": g_turn, "speed": speed_change, "altitude": altitude_change,
    "altitude_bound": thrust_bound,
    "speed_bound": lambda run: {},  # needs the loop case's V_ref: speed_bounds()
}

REPORT_CASES = list(CASE_TARGETS)[:11]
RUN_TIMEOUT_S = 600.0


# --------------------------------------------------------------------------------------------
# Building the cases
# --------------------------------------------------------------------------------------------
class Case:
    def __init__(self, case_id, kind, scenario, title):
        self.case_id, self.kind, self.scenario, self.title = case_id, kind, scenario, title


def database_dir(data_dir):
    """The folder to name as aircraft.data_dir, when DATA holds a database."""
    path = os.path.abspath(data_dir)
    return path if os.path.isdir(os.path.join(path, "database")) else None


def report_cases(data_dir):
    cases = []
    for name in REPORT_CASES:
        with open(os.path.join(data_dir, "scenarios", name + ".json")) as f:
            scenario = json.load(f)
        scenario.pop("$schema", None)
        if database_dir(data_dir):  # the copy flies DATA's database, as the held-out cases do
            scenario["aircraft"]["data_dir"] = database_dir(data_dir)
        cases.append(Case(name, name, scenario, scenario.get("title", name)))
    return cases


def held_out_scenario(condition, manoeuvre, data_dir):
    _, sweep, mach, altitude, mass = condition
    aircraft = {"mass_kg": mass, "sweep_deg": sweep, "database": HELD_OUT_DATABASE,
                "drag_index": 0}
    if database_dir(data_dir):
        aircraft["data_dir"] = database_dir(data_dir)
    return {"title": "held-out condition", "aircraft": aircraft,
            "trim": {"mach": mach, "altitude_ft": altitude}, "units": "SI",
            "output_rate_hz": 10, "manoeuvres": [manoeuvre]}


def held_out_manoeuvres(condition, turn_g):
    altitude = condition[3]
    bank = {"type": "level_turn", "direction": "right", "termination": "duration",
            "bank_duration_s": HELD_BANK_S, "specification": "bank_angle", "bank_deg": BANK_DEG,
            "delay_s": 2, "duration_s": HELD_BANK_S + 15}
    gturn = dict(bank, specification="normal_accel", normal_accel_g=turn_g)
    del gturn["bank_deg"]
    out = [("bank60", "bank60", bank), ("gturn", f"turn{turn_g:g}g", gturn)]
    for sign, tag in ((1, "+"), (-1, "-")):
        speed = {"type": "accel_decel", "profile": "one_way", "change_duration_s": 20,
                 "speed_change_pct": sign * SPEED_CHANGE_PCT, "delay_s": 5, "duration_s": 45}
        out.append(("speed", f"speed{tag}{SPEED_CHANGE_PCT:g}%", speed))
        out.append(("speed_bound", f"speed{tag}{SPEED_CHANGE_PCT:g}%_bound",
                    speed_bound_manoeuvre(speed, sign)))
    for sign, tag in ((1, "+"), (-1, "-")):
        if altitude + sign * ALTITUDE_CHANGE_FT < LOWEST_DESCENT_END_FT:
            continue
        change = {"type": "altitude_change", "altitude_change_ft": sign * ALTITUDE_CHANGE_FT,
                  "normal_accel_max_g": turn_g, "normal_accel_min_g": 0,
                  "throttle": {"mode": "constant_speed"}, "delay_s": ALTITUDE_CHANGE_DELAY_S,
                  "duration_s": ALTITUDE_CHANGE_DURATION_S}
        out.append(("altitude", f"alt{tag}{ALTITUDE_CHANGE_FT:g}ft", change))
        out.append(("altitude_bound", f"alt{tag}{ALTITUDE_CHANGE_FT:g}ft_bound",
                    thrust_bound_manoeuvres(change, sign)))
    return out


def speed_bound_manoeuvre(speed, sign):
    """The speed change `speed` with the lever at its limit: the report's throttle step
    (§4.1: the altitude held, the lever scripted) to idle (slowing) or full afterburner
    (speeding up), THROTTLE_STEP_LEAD_S before the speed reference starts, held to the end.
    Its speeds against the loop case's own V_ref give the bound (speed_bounds)."""
    step_s = THROTTLE_STEP_LEAD_S
    return {"type": "throttle_step", "change_mode": "absolute",
            "throttle_change": THROTTLE_FULL_TRAVEL if sign > 0 else -THROTTLE_FULL_TRAVEL,
            "hold_s": speed["duration_s"], "delay_s": speed["delay_s"] - step_s,
            "duration_s": speed["duration_s"]}


def thrust_bound_manoeuvres(change, sign):
    """The altitude change `change` flown with the lever at its limit: a throttle step to idle
    (descent) or full afterburner (climb) that ends as the reference starts, then the same
    change with the lever held. The step's lever change runs past either end of the lever's
    range, which the throttle profile clamps."""
    step_s = THROTTLE_STEP_LEAD_S
    lever_change = THROTTLE_FULL_TRAVEL if sign > 0 else -THROTTLE_FULL_TRAVEL
    step = {"type": "throttle_step", "change_mode": "absolute", "throttle_change": lever_change,
            "hold_s": ALTITUDE_CHANGE_DURATION_S + step_s, "delay_s": change["delay_s"] - step_s,
            "duration_s": change["delay_s"]}
    held = dict(change, throttle={"mode": "constant_throttle"}, delay_s=0)
    return [step, held]


def trim_point(app, data_dir, condition, extra):
    """`f111sim trim --json` at the condition (extra: a steady turn): its JSON (status,
    throttle, alpha_deg, ...), or {"status": why not} when it printed none."""
    _, sweep, mach, altitude, mass = condition
    command = [app, "trim", "--mass-kg", f"{mass:g}", "--sweep-deg", f"{sweep:g}", "--mach",
               f"{mach:g}", "--altitude-ft", f"{altitude:g}", "--database", HELD_OUT_DATABASE,
               "--json", *extra]
    if database_dir(data_dir):
        command += ["--data-dir", database_dir(data_dir)]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    try:
        return json.loads(result.stdout)
    except ValueError:
        return {"status": (result.stderr.strip() or "no output").splitlines()[-1]}


def trims_with_margin(trim):
    """Trimmed, with the lever inside LEVER_MARGIN."""
    return (trim.get("status") == "converged" and
            LEVER_MARGIN[0] <= trim.get("throttle", 0.0) <= LEVER_MARGIN[1])


def lift_margin(app, data_dir, condition, turn_g):
    """The lift for LIFT_MARGIN_G more than a steady turn at turn_g needs is there (the steady
    turn may lack the thrust: a transient does not need it)."""
    trim = trim_point(app, data_dir, condition, ["--turn-g", f"{turn_g + LIFT_MARGIN_G:g}"])
    return trim.get("status") in ("converged", "insufficient thrust")


def feasible_turn(app, data_dir, condition, extra, turn_g):
    return (trims_with_margin(trim_point(app, data_dir, condition, extra)) and
            lift_margin(app, data_dir, condition, turn_g))


def neighbours(condition):
    cid, sweep, mach, altitude, mass = condition
    yield condition
    for dm, dh in NEIGHBOUR_OFFSETS:
        m = min(max(mach + dm, MACH_RANGE[0]), MACH_RANGE[1])
        h = min(max(altitude + dh, ALTITUDE_RANGE_FT[0]), ALTITUDE_RANGE_FT[1])
        if (m, h) != (mach, altitude):
            yield (cid, sweep, round(m, 3), h, mass)


def settle_condition(app, data_dir, condition):
    """The condition (or its first neighbour that trims with margin in level flight and in the
    60 deg bank) and the highest steady-turn g that trims with margin; (None, None) if none."""
    bank_g = 1.0 / math.cos(math.radians(BANK_DEG))
    for candidate in neighbours(condition):
        if not (trims_with_margin(trim_point(app, data_dir, candidate, [])) and
                feasible_turn(app, data_dir, candidate, ["--bank-deg", f"{BANK_DEG:g}"],
                              bank_g)):
            continue
        for g in TURN_G_CANDIDATES:
            if feasible_turn(app, data_dir, candidate, ["--turn-g", f"{g:g}"], g):
                return candidate, g
    return None, None


def held_out_cases(app, data_dir, jobs):
    """Cases for every held-out condition that trims; the conditions used and those skipped."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        settled = list(pool.map(lambda c: settle_condition(app, data_dir, c),
                                HELD_OUT_CONDITIONS))
    cases, used, skipped = [], [], []
    for listed, (condition, turn_g) in zip(HELD_OUT_CONDITIONS, settled):
        if condition is None:
            skipped.append({"condition": listed, "reason": "no trim with lever and lift margin "
                            "(level or 60 deg bank), nor at a neighbour"})
            continue
        used.append({"condition": condition, "listed": listed, "turn_g": turn_g,
                     "replaced": condition != listed})
        cid, sweep, mach, altitude, mass = condition
        for kind, tag, manoeuvre in held_out_manoeuvres(condition, turn_g):
            title = f"L{sweep:g}/M{mach:g}/{altitude / 1000:g}kft/{mass / 1000:g}t"
            scenario = held_out_scenario(condition, manoeuvre, data_dir)
            if kind == "altitude_bound":
                scenario["manoeuvres"] = manoeuvre
            if kind in ("altitude_bound", "speed_bound"):
                scenario["title"] += " (the lever at its limit)"
            scenario["title"] = f"held-out {cid} {title}: {tag}"
            cases.append(Case(f"{cid}_{tag}", kind, scenario, title))
    return cases, used, skipped


# --------------------------------------------------------------------------------------------
# Flying
# --------------------------------------------------------------------------------------------
def safe_name(gains):
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in os.path.basename(gains))


def gains_argument(gains):
    """A schedule file is named by its absolute path (the scenario copy lives elsewhere)."""
    return os.path.abspath(gains) if os.path.isfile(gains) else gains


def fly(app, case, gains, via, work):
    """Flies one case with one schedule; returns {metric: value} and a note ('' when ok)."""
    folder = os.path.join(work, safe_name(gains), case.case_id)
    os.makedirs(folder, exist_ok=True)
    scenario = json.loads(json.dumps(case.scenario))
    command = [app, "run", os.path.join(folder, "scenario.json"), "--out",
               os.path.join(folder, "out")]
    if gains != "none":
        if via == "scenario":
            scenario["controller_gains"] = gains_argument(gains)
        else:
            command += ["--gains", gains_argument(gains)]
    with open(os.path.join(folder, "scenario.json"), "w") as f:
        json.dump(scenario, f, indent=1)
    try:
        result = subprocess.run(command, capture_output=True, text=True, check=False,
                                timeout=RUN_TIMEOUT_S)
        note = "" if result.returncode == 0 else \
            f"exit {result.returncode}: " + failure_reason(folder, result)
    except subprocess.TimeoutExpired:
        note = f"no result within {RUN_TIMEOUT_S:g} s"
    try:
        values = METRICS[case.kind](Run(os.path.join(folder, "out"), scenario))
    except Exception as error:  # no output to read: every metric of the case fails
        values = {}
        note = note or f"unreadable output: {error}"
    return values, note


def failure_reason(folder, result):
    try:
        with open(os.path.join(folder, "out", "summary.json")) as f:
            failure = json.load(f).get("failure") or {}
        reason = " ".join(str(failure.get(k, "")) for k in ("kind", "reason")).strip()
        if reason:
            return reason
    except (OSError, ValueError):
        pass
    lines = [x for x in (result.stderr or result.stdout).splitlines() if x.strip()]
    return lines[0].strip() if lines else "no reason given"


def fly_all(app, cases, schedules, via, work, jobs):
    results = {}
    tasks = [(g, c) for g in schedules for c in cases]
    done = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(fly, app, c, g, via, work): (g, c.case_id) for g, c in tasks}
        for future in concurrent.futures.as_completed(futures):
            results[futures[future]] = future.result()
            done += 1
            if sys.stderr.isatty():
                print(f"\rflown {done}/{len(tasks)}", end="", file=sys.stderr, flush=True)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    return results


# --------------------------------------------------------------------------------------------
# Judging and reporting
# --------------------------------------------------------------------------------------------
def judge(cases, schedules, results, baseline):
    rows = []
    for case in cases:
        for key, label, target in CASE_TARGETS[case.kind]:
            row = {"case": case.case_id, "title": case.title, "metric": key, "label": label,
                   "results": {}}
            base = None
            if baseline is not None:
                # A baseline run that failed gives no relative target: the absolute one holds.
                base_values, base_note = results[(baseline, case.case_id)]
                base = None if base_note else base_values.get(key)
            row["target"] = "info" if target is None else target.text(base)
            row["baseline"] = base
            for g in schedules:
                values, note = results[(g, case.case_id)]
                value = values.get(key)
                bound = thrust_limit(results, g, case, key)
                if target is None:
                    ok = None
                else:
                    ok = bool(not note and target.passes(value, base))
                    if bound is not None and not note:
                        # The bound only relaxes the target, never tightens it.
                        ok = ok or (value is not None and
                                    value <= bound + THRUST_LIMITED_MARGIN_MPS)
                        note = (f"thrust-limited: the lever's limit alone leaves {bound:.3g} "
                                f"m/s; also met by <= that + {THRUST_LIMITED_MARGIN_MPS:g}")
                row["results"][g] = {"value": value, "pass": ok, "note": note}
            rows.append(row)
    return rows


def speed_bounds(cases, schedules, results, work):
    """Fills each speed change's bound twin: how far the lever-limited flight's speed trails
    the loop case's own V_ref (above it when slowing, below it when speeding up). No throttle
    loop holding the altitude can do better: any other lever history gives more thrust when
    slowing, less when speeding up, at every instant."""
    for case in cases:
        if case.kind != "speed_bound":
            continue
        loop_id = case.case_id[:-len("_bound")]
        slowing = case.scenario["manoeuvres"][0]["throttle_change"] < 0
        for g in schedules:
            values, note = results[(g, case.case_id)]
            loop_values, loop_note = results[(g, loop_id)]
            if note or loop_note:
                continue
            try:
                bound = Run(os.path.join(work, safe_name(g), case.case_id, "out"), case.scenario)
                loop = Run(os.path.join(work, safe_name(g), loop_id, "out"), case.scenario)
            except (OSError, ValueError) as error:
                results[(g, case.case_id)] = ({}, f"unreadable output: {error}")
                continue
            n = min(len(bound["t_s"]), len(loop["t_s"]))
            ref = filled_reference(loop, "tas_ref_mps", loop.first("tas_mps"))[:n]
            trail = bound["tas_mps"][:n] - ref
            values["thrust_bound"] = finite_max(trail if slowing else -trail)


def thrust_limit(results, schedule, case, key):
    """The thrust bound of an altitude or speed change's speed error when it exceeds the
    absolute target (the case is thrust-limited), else None."""
    if case.kind not in ("altitude", "speed") or key != "speed_error":
        return None
    values, note = results.get((schedule, case.case_id + "_bound"), ({}, "missing"))
    bound = values.get("thrust_bound")
    if note or bound is None or not math.isfinite(bound) or bound <= SPEED_REL.b:
        return None
    return bound


def fmt(value):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "n/a"
    return f"{value:.4g}" if abs(value) < 1e4 else f"{value:.0f}"


def verdict(result):
    if result["pass"] is None:
        return ""
    return "PASS" if result["pass"] else "FAIL"


def summary_counts(rows, schedules):
    counts = {}
    for g in schedules:
        judged = [r["results"][g]["pass"] for r in rows if r["results"][g]["pass"] is not None]
        counts[g] = {"met": sum(judged), "total": len(judged)}
    return counts


def console_table(rows, schedules):
    headers = ["case", "metric", "target"]
    for g in schedules:
        headers += [g, ""]
    table = []
    for r in rows:
        line = [r["case"], r["label"], r["target"]]
        for g in schedules:
            result = r["results"][g]
            line += [fmt(result["value"]), verdict(result)]
        table.append(line)
    widths = [max(len(h), *(len(t[i]) for t in table)) if table else len(h)
              for i, h in enumerate(headers)]
    out = ["  ".join(h.ljust(w) for h, w in zip(headers, widths)),
           "  ".join("-" * w for w in widths)]
    previous = None
    for r, line in zip(rows, table):
        if previous is not None and r["case"] != previous:
            out.append("")
        previous = r["case"]
        out.append("  ".join(x.ljust(w) for x, w in zip(line, widths)).rstrip())
    notes = sorted({(g, r["case"], r["results"][g]["note"]) for r in rows for g in schedules
                    if r["results"][g]["note"]})
    for g, case, note in notes:
        out.append(f"  {g} {case}: {note}")
    return "\n".join(out)


def markdown_table(rows, schedules, counts):
    def cell(text):
        return text.replace("|", "\\|")

    head = "| case | metric | target | " + " | ".join(map(cell, schedules)) + " |"
    out = [head, "|" + "---|" * (3 + len(schedules))]
    notes = {}
    for r in rows:
        cells = []
        for g in schedules:
            result = r["results"][g]
            text = fmt(result["value"])
            if verdict(result):
                text += " " + ("✓" if result["pass"] else "✗")
            if result["note"]:
                text += " (run failed)"
                notes[(g, r["case"])] = result["note"]
            cells.append(text)
        out.append(f"| {r['case']} | {cell(r['label'])} | {cell(r['target'])} | "
                   + " | ".join(cells) + " |")
    out.append("")
    for (g, case), note in sorted(notes.items()):
        out.append(f"- {g} {case}: {note}")
    if notes:
        out.append("")
    out.append("Targets met: " + ", ".join(
        f"{g} {c['met']} of {c['total']}" for g, c in counts.items()))
    return "\n".join(out) + "\n"


def condition_lines(used, skipped):
    out = []
    for u in used:
        cid, sweep, mach, altitude, mass = u["condition"]
        text = (f"  {cid}: sweep {sweep:g} deg, M {mach:g}, {altitude:g} ft, {mass:g} kg, "
                f"g-turn {u['turn_g']:g} g")
        if u["replaced"]:
            text += f" (replaces listed {u['listed'][1:]})"
        out.append(text)
    for s in skipped:
        out.append(f"  {s['condition'][0]} skipped: {s['reason']} {s['condition'][1:]}")
    return out


def without_nan(value):
    """JSON has no nan: a missing or non-finite number is null."""
    if isinstance(value, dict):
        return {k: without_nan(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [without_nan(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--app", required=True, help="the f111sim executable")
    parser.add_argument("--data-dir", default="data",
                        help="folder holding scenarios/ (and database/) (default data)")
    parser.add_argument("--gains", action="append", default=[],
                        help="report | tuned | FILE | none (no flag); repeatable")
    parser.add_argument("--gains-via", choices=("flag", "scenario"), default="flag",
                        help="pass the schedule as --gains (flag) or as controller_gains")
    parser.add_argument("--work", required=True, help="folder for the scenarios and runs")
    parser.add_argument("--json", help="write the results as JSON here")
    parser.add_argument("--markdown", help="write the before/after table as Markdown here")
    parser.add_argument("--check", help="exit 1 unless this schedule meets every target")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--quick", action="store_true",
                        help="only Appendix E and the ten report examples")
    return parser.parse_args(argv)


def main(argv):
    args = parse_args(argv)
    started = time.monotonic()
    schedules = list(dict.fromkeys(args.gains))
    if args.check and args.check not in schedules:
        schedules.append(args.check)
    baseline = next((g for g in ("report", "none") if g in schedules), None)
    if baseline is None and args.check and not args.quick:
        schedules.insert(0, "report")
        baseline = "report"
    if not schedules:
        print("no --gains given", file=sys.stderr)
        return 2
    app = os.path.abspath(args.app)
    cases = report_cases(args.data_dir)
    used, skipped = [], []
    if not args.quick:
        held, used, skipped = held_out_cases(app, args.data_dir, args.jobs)
        cases += held
    results = fly_all(app, cases, schedules, args.gains_via, args.work, args.jobs)
    speed_bounds(cases, schedules, results, args.work)
    rows = judge(cases, schedules, results, baseline)
    counts = summary_counts(rows, schedules)
    elapsed = time.monotonic() - started

    print(console_table(rows, schedules))
    print()
    if not args.quick:
        print(f"held-out conditions ({len(used)} flown, {len(skipped)} skipped; "
              f"relative targets against '{baseline}'):")
        print("\n".join(condition_lines(used, skipped)))
    for g, c in counts.items():
        print(f"{g}: {c['met']} of {c['total']} targets met")
    print(f"{len(cases) * len(schedules)} runs in {elapsed:.0f} s (--jobs {args.jobs})")

    if args.json:
        with open(args.json, "w") as f:
            json.dump(without_nan({"schedules": schedules, "baseline": baseline, "rows": rows,
                                   "summary": counts, "held_out": used, "skipped": skipped,
                                   "elapsed_s": elapsed, "jobs": args.jobs}), f, indent=1)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(markdown_table(rows, schedules, counts))
    if args.check:
        c = counts[args.check]
        return 0 if c["met"] == c["total"] else 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
