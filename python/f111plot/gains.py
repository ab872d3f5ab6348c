"""Figures of a tune output's gains against condition (issue 26): Table 6's and the tuned.

`f111sim tune --out OUT` writes OUT/gains.csv (one row per condition of its grid: sweep_deg, mach,
altitude_ft, mass_kg, trimmed, the fifteen scheduled gains as tuned, then the same fifteen as
Table 6 gives them, prefixed `table6_`; apps/f111sim/tune_command.cc) and then runs
`f111sim-plot-gains OUT`, which calls plot_gains(OUT). Per tuned loop (bank, velocity, altitude, alpha, climb_angle)
it writes OUT/gains_<loop>.png: one row of panels per gain of the loop, one column per altitude
(and mass, when the grid has more than one), the gain against Mach with one colour per sweep, the
tuned gain solid and Table 6's dashed. A condition that did not trim has no gains (the schedule
takes its nearest trimmed neighbour's there, docs/tuning.md): it is left out of the lines and
marked with a cross on the Mach axis.

The tuned gains are each condition's optimum, before the schedule's smoothing across the grid.
"""

import argparse
import csv
import math
import sys
import textwrap
from pathlib import Path

from matplotlib import colormaps
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.transforms import blended_transform_factory

from .errors import PlotInputError
from .figure import save_figure
from .rundata import columns_from_rows
from .run import parse_formats

GAINS_FILE = "gains.csv"
TABLE6_PREFIX = "table6_"
CONDITION_COLUMNS = ("sweep_deg", "mach", "altitude_ft", "mass_kg", "trimmed")
# The tuned loops, inner first (src/tune/tune.cc tuned_gain_indices): the figure's file name,
# its title and per gain the gains.csv column, the symbol of docs/tuning.md and the units of
# docs/gain_schedules.md.
LOOPS = (
    ("bank", "Bank-angle loop", (
        ("bank_proportional_per_deg", "Kφp", "stick/deg"),
        ("bank_integral_per_deg_s", "Kφi", "stick/(deg s)"),
        ("bank_derivative_per_degps", "Kφd", "stick/(deg/s)"))),
    ("velocity", "Airspeed loop", (
        ("velocity_proportional_per_mps", "KVp", "lever/(m/s)"),
        ("velocity_integral_per_m", "KVi", "lever/m"),
        ("velocity_derivative_per_mps2", "KVd", "lever/(m/s²)"))),
    ("altitude", "Altitude loop", (
        ("altitude_proportional_per_m", "Khp", "stick/m"),
        ("altitude_derivative_per_mps", "Khd", "stick/(m/s)"),
        ("altitude_climb_angle_per_deg", "Khγ", "stick/deg"))),
    ("alpha", "Angle-of-attack loop", (
        ("alpha_proportional_per_deg", "Kαp", "stick/deg"),
        ("alpha_integral_per_deg_s", "Kαi", "stick/(deg s)"),
        ("alpha_alpha_rate_per_degps", "Kα̇", "stick/(deg/s)"))),
    ("climb_angle", "Climb-angle loop", (
        ("climb_angle_proportional_per_deg", "Kγp", "stick/deg"),
        ("climb_angle_integral_per_deg_s", "Kγi", "stick/(deg s)"),
        ("climb_angle_climb_rate_per_degps", "Kγ̇", "stick/(deg/s)"))),
)
DEFAULT_FORMATS = ("png",)
DEFAULT_DPI = 100
EXIT_OK = 0
EXIT_BAD_INPUT = 2

# The page, in inches: a fixed panel size, so that a figure's size follows from its columns.
PANEL_WIDTH_IN = 2.7
PANEL_HEIGHT_IN = 1.75
LEFT_MARGIN_IN = 0.95
RIGHT_MARGIN_IN = 0.2
TITLE_IN = 0.75
AXIS_LABELS_IN = 0.5  # the bottom row's Mach tick labels and axis label
LEGEND_ROW_IN = 0.25
LEGEND_ENTRY_IN = 1.05  # the width of a legend entry ("Λ 72.5°" and its line)
CAPTION_FONT_PT = 7.0
CAPTION_LINE_IN = 0.14
CAPTION_CHAR_IN = 0.06  # a generous mean character width of DejaVu Sans at 7 pt
EDGE_IN = 0.08
PANEL_SPACING = 0.12  # between panels, a fraction of a panel's width or height (room for ticks)
# The sweeps' colours: a qualitative map while it has enough colours, else a sequential one.
QUALITATIVE_COLOURS = "tab10"
QUALITATIVE_COUNT = 10
SEQUENTIAL_COLOURS = "viridis"
TUNED_STYLE = {"linestyle": "-", "marker": "o", "markersize": 3.0, "linewidth": 1.2}
TABLE6_STYLE = {"linestyle": "--", "marker": "+", "markersize": 4.0, "linewidth": 1.0}
UNTRIMMED_STYLE = {"marker": "x", "markersize": 5.0, "linestyle": "none"}
UNTRIMMED_MARK_Y = 0.04  # the crosses' height in the panel, as a fraction of it
# A palette PNG (save_figure): the full grid's figures are 150-260 kB in full colour, under 80 kB
# so, with no visible difference.
PNG_COLOURS = 256


def read_gains(out_dir):
    """{column: array} of OUT/gains.csv; PlotInputError naming the file and what is wrong."""
    folder = Path(out_dir)
    if not folder.is_dir():
        raise PlotInputError(folder, "tune output folder not found (give the --out folder of "
                             "`f111sim tune`, holding gains.csv)")
    path = folder / GAINS_FILE
    if not path.is_file():
        raise PlotInputError(path, "file not found (expected the gains.csv that `f111sim tune` "
                             "writes into its --out folder; a --shard run writes none)")
    with path.open(newline="") as stream:
        rows = list(csv.reader(stream))
    if not rows or not any(cell.strip() for cell in rows[0]):
        raise PlotInputError(path, "empty file: no header line with the column names")
    header = [name.strip() for name in rows[0]]
    missing = [name for name in required_columns() if name not in header]
    if missing:
        raise PlotInputError(path, "missing column(s) " + ", ".join(missing) + " (gains.csv of "
                             "`f111sim tune` has the condition, each gain tuned and as Table 6 "
                             "gives it)")
    body = [row for row in rows[1:] if row]
    if not body:
        raise PlotInputError(path, "no conditions: the header is there but no rows follow")
    return columns_from_rows(path, header, body)


def required_columns():
    gains = [column for _, _, loop_gains in LOOPS for column, _, _ in loop_gains]
    return list(CONDITION_COLUMNS) + gains + [TABLE6_PREFIX + column for column in gains]


def distinct(values):
    return sorted(set(float(v) for v in values))


def sweep_colours(sweeps):
    """{sweep: colour}, in sweep order (the same sweeps always get the same colours)."""
    if len(sweeps) <= QUALITATIVE_COUNT:
        palette = colormaps[QUALITATIVE_COLOURS]
        return {sweep: palette(i) for i, sweep in enumerate(sweeps)}
    palette = colormaps[SEQUENTIAL_COLOURS]
    return {sweep: palette(i / (len(sweeps) - 1)) for i, sweep in enumerate(sweeps)}


def panel_columns(gains):
    """The (mass, altitude) of each column of panels, and each column's heading."""
    masses = distinct(gains["mass_kg"])
    columns = [(mass, altitude) for mass in masses for altitude in distinct(gains["altitude_ft"])]
    headings = [f"h {altitude:g} ft" + (f", m {mass:g} kg" if len(masses) > 1 else "")
                for mass, altitude in columns]
    return columns, headings


def line(gains, column, sweep, mass, altitude):
    """(machs, values) of one sweep at one altitude and mass, in Mach order; a condition that
    did not trim is nan, so that the line breaks there."""
    machs, values = [], []
    for i in range(len(gains["mach"])):
        if (gains["sweep_deg"][i], gains["mass_kg"][i], gains["altitude_ft"][i]) != (
                sweep, mass, altitude):
            continue
        machs.append(float(gains["mach"][i]))
        values.append(float(gains[column][i]) if gains["trimmed"][i] else math.nan)
    order = sorted(range(len(machs)), key=lambda k: machs[k])
    return [machs[k] for k in order], [values[k] for k in order]


def untrimmed(gains, mass, altitude):
    """(mach, sweep) of the conditions at this altitude and mass that did not trim."""
    return sorted((float(gains["mach"][i]), float(gains["sweep_deg"][i]))
                  for i in range(len(gains["mach"]))
                  if not gains["trimmed"][i] and gains["mass_kg"][i] == mass
                  and gains["altitude_ft"][i] == altitude)


def draw_panel(ax, gains, column, mass, altitude, colours):
    for sweep, colour in colours.items():
        machs, tuned = line(gains, column, sweep, mass, altitude)
        _, table6 = line(gains, TABLE6_PREFIX + column, sweep, mass, altitude)
        ax.plot(machs, tuned, color=colour, **TUNED_STYLE)
        ax.plot(machs, table6, color=colour, **TABLE6_STYLE)
    on_axis = blended_transform_factory(ax.transData, ax.transAxes)
    for mach, sweep in untrimmed(gains, mass, altitude):
        ax.plot([mach], [UNTRIMMED_MARK_Y], transform=on_axis, color=colours[sweep],
                clip_on=False, **UNTRIMMED_STYLE)
    ax.tick_params(labelsize=7.5)
    ax.grid(True, linewidth=0.3, alpha=0.6)


def legend_entries(colours, any_untrimmed):
    entries = [(Line2D([], [], color=colour, **TUNED_STYLE), f"Λ {sweep:g}°")
               for sweep, colour in colours.items()]
    entries.append((Line2D([], [], color="black", **TUNED_STYLE), "tuned"))
    entries.append((Line2D([], [], color="black", **TABLE6_STYLE), "Table 6"))
    if any_untrimmed:
        entries.append((Line2D([], [], color="black", **UNTRIMMED_STYLE), "did not trim"))
    return entries


def caption(gains):
    count = len(gains["trimmed"])
    failed = sum(1 for trimmed in gains["trimmed"] if not trimmed)
    text = ("Tuned: each condition's optimum (gains.csv), before the schedule's smoothing "
            "across the grid. Table 6: the report's gains at the condition.")
    if failed:
        text += (f" {failed} of {count} conditions did not trim: no gains there (× on the "
                 "Mach axis, in the sweep's colour); the schedule takes the nearest trimmed "
                 "condition's.")
    return text


class _Page:
    """The inch layout of one loop's figure: the titles, a row of panels per gain, a column
    per altitude (and mass), then the Mach labels, the legend and the caption."""

    def __init__(self, columns, rows, legend_entries_count, caption_text):
        self.width_in = LEFT_MARGIN_IN + columns * PANEL_WIDTH_IN + RIGHT_MARGIN_IN
        self.legend_columns = max(1, min(legend_entries_count,
                                         int(self.width_in // LEGEND_ENTRY_IN)))
        legend_rows = math.ceil(legend_entries_count / self.legend_columns)
        self.caption = "\n".join(textwrap.wrap(caption_text,
                                               int(self.width_in / CAPTION_CHAR_IN)))
        self.caption_in = EDGE_IN + (self.caption.count("\n") + 1) * CAPTION_LINE_IN
        self.legend_in = legend_rows * LEGEND_ROW_IN
        self.bottom_in = self.caption_in + self.legend_in + AXIS_LABELS_IN
        self.height_in = TITLE_IN + rows * PANEL_HEIGHT_IN + self.bottom_in


def render(gains, loop_title, loop_gains):
    """The figure of one loop: a row per gain, a column per altitude (and mass)."""
    columns, headings = panel_columns(gains)
    colours = sweep_colours(distinct(gains["sweep_deg"]))
    handles, labels = zip(*legend_entries(colours, not all(gains["trimmed"])))
    page = _Page(len(columns), len(loop_gains), len(labels), caption(gains))
    figure = Figure(figsize=(page.width_in, page.height_in))
    figure.subplots_adjust(left=LEFT_MARGIN_IN / page.width_in,
                           right=1.0 - RIGHT_MARGIN_IN / page.width_in,
                           top=1.0 - TITLE_IN / page.height_in,
                           bottom=page.bottom_in / page.height_in, wspace=PANEL_SPACING,
                           hspace=PANEL_SPACING)
    axes = figure.subplots(len(loop_gains), len(columns), sharex=True, sharey="row",
                           squeeze=False)
    for row, (column, symbol, units) in enumerate(loop_gains):
        for k, (mass, altitude) in enumerate(columns):
            draw_panel(axes[row][k], gains, column, mass, altitude, colours)
        axes[row][0].set_ylabel(f"{symbol} ({units})", fontsize=8)
    for k, heading in enumerate(headings):
        axes[0][k].set_title(heading, fontsize=9)
        axes[-1][k].set_xlabel("Mach number", fontsize=8)
    masses = distinct(gains["mass_kg"])
    mass_text = f", m {masses[0]:g} kg" if len(masses) == 1 else ""
    figure.suptitle(f"{loop_title} gains against condition{mass_text}: tuned (solid) and "
                    "Table 6 (dashed)", fontsize=10)
    figure.legend(handles, labels, loc="lower center", ncol=page.legend_columns, fontsize=7.5,
                  frameon=False, bbox_to_anchor=(0.5, page.caption_in / page.height_in),
                  borderaxespad=0.0)
    figure.text(0.5, EDGE_IN / page.height_in, page.caption, ha="center", va="bottom",
                fontsize=CAPTION_FONT_PT, color="0.25")
    return figure


def plot_gains(out_dir, target_dir=None, formats=DEFAULT_FORMATS, dpi=DEFAULT_DPI):
    """Writes <target_dir>/gains_<loop>.<format> per loop and format; returns the paths.

    target_dir defaults to the tune output folder itself."""
    if dpi <= 0:
        raise PlotInputError("--dpi", f"{dpi} is not allowed: a positive number")
    gains = read_gains(out_dir)
    target = Path(target_dir) if target_dir else Path(out_dir)
    target.mkdir(parents=True, exist_ok=True)
    written = []
    for name, title, loop_gains in LOOPS:
        written += save_figure(render(gains, title, loop_gains), target, f"gains_{name}",
                               formats, dpi, png_colours=PNG_COLOURS)
    return written


def build_parser():
    parser = argparse.ArgumentParser(
        prog="f111sim-plot-gains",
        description="Figures of the gains of an `f111sim tune` output folder against condition: "
        "per tuned loop (bank, velocity, altitude) gains_<loop>.png, each gain against Mach, one "
        "colour per sweep, one column per altitude, tuned solid and Table 6 dashed.")
    parser.add_argument("tune_dir", metavar="TUNE_DIR", help="folder holding gains.csv (the "
                        "--out of `f111sim tune`)")
    parser.add_argument("--out", metavar="DIR", help="output folder (default: TUNE_DIR)")
    parser.add_argument("--format", default=",".join(DEFAULT_FORMATS),
                        help="comma-separated formats: png, svg, pdf (default: png)")
    parser.add_argument("--dpi", type=float, default=DEFAULT_DPI,
                        help=f"raster resolution (default: {DEFAULT_DPI})")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        written = plot_gains(args.tune_dir, args.out, parse_formats(args.format), args.dpi)
    except PlotInputError as error:
        print(f"f111sim-plot-gains: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for path in written:
        print(path)
    return EXIT_OK


if __name__ == "__main__":
    raise SystemExit(main())
