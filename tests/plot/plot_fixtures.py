"""Synthetic run folders for the f111plot unit tests: flights whose shape is known exactly."""

import json
import math
from pathlib import Path

import numpy as np

ALL_COLUMNS = (
    "t_s", "manoeuvre", "tas_mps", "mach", "qbar_Pa", "alpha_deg", "beta_deg", "gamma_deg",
    "theta_deg", "phi_deg", "psi_deg", "heading_deg", "p_radps", "q_radps", "r_radps", "an_g",
    "xe_m", "ye_m", "h_ft", "mass_kg", "fuel_flow_lbph", "throttle", "throttle_lagged",
    "stick_lon", "stick_lat", "pedal", "elevator_deg", "aileron_deg", "rudder_deg",
    "spoiler_deg", "thrust_N", "drag_N", "tas_ref_mps", "alpha_ref_deg", "h_ref_ft",
    "gamma_ref_deg", "phi_ref_deg", "an_ref_g", "heading_ref_deg", "xe_ref_m", "ye_ref_m",
)
REFERENCE_COLUMNS = [c for c in ALL_COLUMNS if "_ref_" in c]
GRAVITY_MPS2 = 9.807


def level_flight(duration_s=20.0, rate_hz=10.0, tas_mps=200.0, altitude_ft=1000.0):
    """Straight and level: every column constant, every reference unused (nan)."""
    t = np.arange(0.0, duration_s + 0.5 / rate_hz, 1.0 / rate_hz)
    columns = {name: np.zeros_like(t) for name in ALL_COLUMNS}
    columns.update(t_s=t, manoeuvre=np.ones_like(t), tas_mps=np.full_like(t, tas_mps),
                   h_ft=np.full_like(t, altitude_ft), alpha_deg=np.full_like(t, 3.0),
                   an_g=np.ones_like(t), throttle=np.full_like(t, 4.0),
                   throttle_lagged=np.full_like(t, 4.0), xe_m=tas_mps * t)
    for name in REFERENCE_COLUMNS:
        columns[name] = np.full_like(t, math.nan)
    return columns


def level_turn(bank_deg=60.0, turn_start_s=5.0, turn_end_s=15.0, **kwargs):
    """A coordinated level turn at constant bank: heading rate g tan(phi) / V (right, so the
    heading rises), on a circle of radius V^2 / (g tan phi)."""
    columns = level_flight(**kwargs)
    t, v = columns["t_s"], columns["tas_mps"][0]
    rate_degps = math.degrees(GRAVITY_MPS2 * math.tan(math.radians(bank_deg)) / v)
    turning_time = np.clip(t - turn_start_s, 0.0, turn_end_s - turn_start_s)
    heading_rad = np.radians(rate_degps * turning_time)
    in_turn = (t > turn_start_s) & (t < turn_end_s)
    columns["phi_deg"] = np.where(in_turn, bank_deg, 0.0)
    columns["phi_ref_deg"] = columns["phi_deg"].copy()
    columns["stick_lat"] = np.where(np.abs(t - turn_start_s) < 0.5, -0.2, 0.0)
    columns["heading_deg"] = np.degrees(heading_rad) % 360.0
    radius_m = v * v / (GRAVITY_MPS2 * math.tan(math.radians(bank_deg)))
    columns["xe_m"] = radius_m * np.sin(heading_rad) + v * (t - turning_time)
    columns["ye_m"] = radius_m * (1.0 - np.cos(heading_rad))
    columns["an_g"] = np.where(in_turn, 1.0 / math.cos(math.radians(bank_deg)), 1.0)
    return columns


def pullup(an_peak_g=4.0, **kwargs):
    """Wings-level pull-up on an an reference; altitude climbs, heading stays 0."""
    columns = level_flight(**kwargs)
    t = columns["t_s"]
    ramp = np.clip((t - 2.0) / 3.0, 0.0, 1.0)
    columns["an_ref_g"] = 1.0 + (an_peak_g - 1.0) * ramp
    columns["an_g"] = columns["an_ref_g"] * 0.98
    columns["alpha_deg"] = 3.0 + 6.0 * ramp
    columns["stick_lon"] = -0.3 * ramp
    columns["h_ft"] = 1000.0 + 50.0 * np.maximum(t - 2.0, 0.0) ** 2
    return columns


def format_value(value):
    return "nan" if math.isnan(value) else repr(float(value))


def write_csv(path, columns, names=ALL_COLUMNS):
    rows = [",".join(names)]
    for i in range(len(columns["t_s"])):
        rows.append(",".join(format_value(columns[name][i]) for name in names))
    Path(path).write_text("\n".join(rows) + "\n")


def write_run(folder, columns, summary=None, names=ALL_COLUMNS):
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    write_csv(folder / "all.csv", columns, names)
    if summary is not None:
        (folder / "summary.json").write_text(json.dumps(summary))
    return folder


def summary_of(spans, title="synthetic flight", failure=None, scenario_types=None):
    """summary.json as `f111sim run` writes it: spans are (type, start_s, end_s) completed."""
    types = scenario_types or [s[0] for s in spans]
    return {
        "status": "failed" if failure else "ok",
        "failure": failure,
        "scenario": {"title": title, "manoeuvres": [{"type": t} for t in types]},
        "manoeuvres": [{"index": i, "type": s[0], "start_time_s": s[1], "end_time_s": s[2],
                        "end_state": {}} for i, s in enumerate(spans, start=1)],
    }
