"""Which panels a run's figure gets, after the report's Figures 13-27.

Left column, "Aircraft control inputs and response": the controls (longitudinal
stick and throttle always, lateral stick when the flight rolls) and every
response that varies and has no reference of its own. Right column, "Reference
trajectories": each reference the manoeuvres use, with its response overlaid,
then the ground track when the flight turns. A response with a reference is
shown once, on the right, over its reference.
"""

from dataclasses import dataclass

import numpy as np

# A quantity "varies" when its range over the flight exceeds these: about the
# smallest change one can read off a report-sized panel.
STICK_RANGE_THRESHOLD = 1e-3  # fraction of travel
THROTTLE_RANGE_THRESHOLD = 1e-3  # lever position, 1..15
ALPHA_RANGE_THRESHOLD_DEG = 0.05
AN_RANGE_THRESHOLD_G = 0.01
ALTITUDE_RANGE_THRESHOLD_FT = 1.0
TAS_RANGE_THRESHOLD_MPS = 0.1
GAMMA_RANGE_THRESHOLD_DEG = 0.1
BANK_RANGE_THRESHOLD_DEG = 1.0
# The flight "turns" (heading and ground-track panels) when its heading moves
# more than this from the start.
TURN_THRESHOLD_DEG = 3.0


@dataclass(frozen=True)
class Series:
    column: str
    label: str
    style: str = "-"  # matplotlib line style: response solid, reference dashed


@dataclass(frozen=True)
class Panel:
    key: str
    ylabel: str
    series: tuple
    time_axis: bool = True  # False for the ground track (Ye against Xe)
    rows: int = 1  # panel rows it takes at least


# The ground track needs height to be read at equal scales.
GROUND_TRACK_ROWS = 2


@dataclass(frozen=True)
class FigurePlan:
    left: tuple  # Panel, top to bottom
    right: tuple

    @property
    def rows(self):
        return max(sum(p.rows for p in self.left), sum(p.rows for p in self.right))

    def panel_count(self):
        return len(self.left) + len(self.right)

    def keys(self):
        return [p.key for p in self.left + self.right]


def _response(key, column, ylabel):
    return Panel(key, ylabel, (Series(column, _short(ylabel)),))


def _short(ylabel):
    return ylabel.split("(")[0].replace("\n", " ").strip()


# Responses in the report's order, each with the reference that tracks it
# (None: no reference exists for it).
RESPONSES = (
    ("tas", "tas_mps", "tas_ref_mps", "True airspeed\n(m/s)"),
    ("alpha", "alpha_deg", "alpha_ref_deg", "Angle of attack\nα (deg)"),
    ("altitude", "h_ft", "h_ref_ft", "Altitude\n(ft)"),
    ("gamma", "gamma_deg", "gamma_ref_deg", "Climb angle\nγ (deg)"),
    ("bank", "phi_deg", "phi_ref_deg", "Bank angle\nφ (deg)"),
    ("an", "an_g", "an_ref_g", "Normal accel.\nan (g)"),
    ("heading", "heading_deg", "heading_ref_deg", "Heading\nψw (deg)"),
)

RANGE_THRESHOLDS = {
    "tas": TAS_RANGE_THRESHOLD_MPS,
    "alpha": ALPHA_RANGE_THRESHOLD_DEG,
    "altitude": ALTITUDE_RANGE_THRESHOLD_FT,
    "gamma": GAMMA_RANGE_THRESHOLD_DEG,
    "bank": BANK_RANGE_THRESHOLD_DEG,
    "an": AN_RANGE_THRESHOLD_G,
    "heading": TURN_THRESHOLD_DEG,
}

# Left-column responses in the report's order (the climb angle is shown only
# against its reference, as Figure 20 does).
LEFT_RESPONSE_ORDER = ("alpha", "an", "altitude", "tas", "bank", "heading")


def unwrap_deg(values):
    """Headings without the 360 deg jumps, nan kept where it was (a reference not in use)."""
    result = np.array(values, dtype=float)
    finite = np.isfinite(result)
    if finite.any():
        result[finite] = np.rad2deg(np.unwrap(np.deg2rad(result[finite])))
    return result


def value_range(values):
    finite = values[np.isfinite(values)]
    return float(finite.max() - finite.min()) if finite.size else 0.0


def heading_change_deg(columns):
    """The largest heading excursion from the start, unwrapped (a 360 deg turn counts 360)."""
    heading = unwrap_deg(columns["heading_deg"])
    return float(np.nanmax(np.abs(heading - heading[0]))) if heading.size else 0.0


def turns(columns):
    return heading_change_deg(columns) > TURN_THRESHOLD_DEG


def rolls(columns):
    return (value_range(columns["stick_lat"]) > STICK_RANGE_THRESHOLD
            or value_range(columns["phi_deg"]) > BANK_RANGE_THRESHOLD_DEG)


def varies(columns, key):
    column = next(c for k, c, _, _ in RESPONSES if k == key)
    if key == "heading":
        return turns(columns)
    return value_range(columns[column]) > RANGE_THRESHOLDS[key]


def control_panels(columns):
    panels = [Panel("stick_lon", "Long. stick\n(−1 aft…0.64 fwd)",
                    (Series("stick_lon", "longitudinal stick"),))]
    if rolls(columns):
        panels.append(Panel("stick_lat", "Lat. stick\n(−1…1, + left)",
                            (Series("stick_lat", "lateral stick"),)))
    panels.append(Panel("throttle", "Throttle lever\nposition (1–15)",
                        (Series("throttle", "lever"), Series("throttle_lagged", "lagged", "--"))))
    return panels


def reference_panels(run):
    panels = []
    for key, column, reference, ylabel in RESPONSES:
        if run.has_reference(reference):
            panels.append(Panel(key, ylabel, (Series(column, "response"),
                                              Series(reference, "reference", "--"))))
    return panels


def ground_track_panel(run):
    series = [Series("ye_m", "response")]
    if run.has_reference("xe_ref_m") and run.has_reference("ye_ref_m"):
        series.append(Series("ye_ref_m", "reference", "--"))
    return Panel("ground_track", "Northward coordinate\nXe (m)", tuple(series), time_axis=False,
                 rows=GROUND_TRACK_ROWS)


def choose_panels(run):
    """The figure layout of a run: see the module documentation."""
    columns = run.columns
    right = reference_panels(run)
    on_right = {p.key for p in right}
    left = control_panels(columns)
    responses = {k: (c, label) for k, c, _, label in RESPONSES}
    for key in LEFT_RESPONSE_ORDER:
        if key not in on_right and varies(columns, key):
            column, label = responses[key]
            left.append(_response(key, column, label))
    if turns(columns):
        right.append(ground_track_panel(run))
    return FigurePlan(left=tuple(left), right=tuple(right))
