"""Drawing a FigurePlan with matplotlib (headless: the caller selects the Agg backend)."""

import io
import textwrap
from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.figure import Figure
from matplotlib.transforms import blended_transform_factory

from .panels import unwrap_deg

# The page, in inches (fixed, so that a figure's size follows from its rows
# alone): a column of panels each side, the titles above, time labels below.
FIGURE_WIDTH_IN = 11.0
PANEL_HEIGHT_IN = 1.45
PANEL_GAP_IN = 0.14
TITLE_LINE_IN = 0.22
HEADINGS_IN = 0.62  # column headings and the manoeuvre labels above the top panels
BOTTOM_MARGIN_IN = 0.5
TICK_LABELS_IN = 0.5  # room for a time axis' tick labels and "Time (s)" inside a column
LEFT_COLUMN_IN = (0.95, 5.15)  # left and right edges of the panels
RIGHT_COLUMN_IN = (6.45, 10.75)
GROUND_TRACK_MAX_ROWS = 3
DEFAULT_DPI = 100
TITLE_WRAP_CHARS = 110
LABEL_FONT_PT = 7.5
LABEL_CHAR_WIDTH_IN = 0.06  # a generous mean character width of DejaVu Sans at 7.5 pt

LEFT_HEADING = "Aircraft control inputs and response"
RIGHT_HEADING = "Reference trajectories"
RESPONSE_COLOUR = "tab:blue"
REFERENCE_COLOUR = "tab:red"
LAGGED_THROTTLE_COLOUR = "tab:orange"
BOUNDARY_COLOUR = "0.45"
FAILURE_COLOUR = "tab:red"
HEADING_COLUMNS = ("heading_deg", "heading_ref_deg")
# Matplotlib salts the SVG's clip-path and marker ids with a random UUID
# unless svg.hashsalt is set: any constant makes them depend on the content.
SVG_ID_SALT = "f111plot"


def save_figure(figure, out_dir, stem, formats, dpi, png_colours=None):
    """Writes figure as out_dir/stem.<format> for each format; returns the paths.

    Metadata that would change between runs (the date, the software
    version) is left out, and the SVG's element ids are salted with a
    constant, so that the same data give the same file. With png_colours,
    a PNG is reduced to a palette of that many colours (at most 256): lines
    on white lose nothing visible and the file is about a third the size."""
    written = []
    for file_format in formats:
        path = Path(out_dir) / f"{stem}.{file_format}"
        metadata = {"Date": None} if file_format in ("svg", "pdf") else {"Software": None}
        with matplotlib.rc_context({"svg.hashsalt": SVG_ID_SALT}):
            if file_format == "png" and png_colours:
                _save_palette_png(figure, path, dpi, png_colours)
            else:
                figure.savefig(path, format=file_format, dpi=dpi, metadata=metadata)
        written.append(path)
    return written


def _save_palette_png(figure, path, dpi, colours):
    # Pillow is a dependency of matplotlib; median cut is deterministic, and
    # Pillow writes no time or software chunk.
    from PIL import Image
    rendered = io.BytesIO()
    figure.savefig(rendered, format="png", dpi=dpi, metadata={"Software": None})
    rendered.seek(0)
    median_cut = getattr(Image, "Quantize", Image).MEDIANCUT  # Pillow < 9.1: a module constant
    with Image.open(rendered) as image:
        image.convert("RGB").quantize(colors=colours, method=median_cut).save(
            path, format="png", optimize=True)


def header_height_in(title_lines):
    return TITLE_LINE_IN * title_lines + HEADINGS_IN


def figure_size_in(plan, title_lines=1):
    """Width and height in inches: fixed width, one band per panel row plus the titles."""
    rows = max(plan.rows, 1)
    panels = rows * PANEL_HEIGHT_IN + (rows - 1) * PANEL_GAP_IN
    return FIGURE_WIDTH_IN, header_height_in(title_lines) + panels + BOTTOM_MARGIN_IN


def run_figure_size_in(run, plan, title=None):
    """The size render_figure gives this run's figure (its title may wrap to several lines)."""
    return figure_size_in(plan, figure_title(run, title).count("\n") + 1)


def figure_title(run, title=None):
    text = title or run.title
    if run.failure:
        text += (f" — FAILED at {run.failure.time_s:.2f} s (manoeuvre {run.failure.manoeuvre}): "
                 f"{run.failure.reason}")
    return "\n".join(textwrap.wrap(text, TITLE_WRAP_CHARS)) or run.name


def plot_values(run, column):
    values = run.columns[column]
    return unwrap_deg(values) if column in HEADING_COLUMNS else values


def _series_colour(series):
    if series.column == "throttle_lagged":
        return LAGGED_THROTTLE_COLOUR
    return REFERENCE_COLOUR if "_ref_" in series.column else RESPONSE_COLOUR


def draw_time_panel(ax, run, panel):
    times = run.columns["t_s"]
    for series in panel.series:
        ax.plot(times, plot_values(run, series.column), series.style,
                color=_series_colour(series), lw=1.1, label=series.label)
    ax.set_ylabel(panel.ylabel, fontsize=8)
    if len(panel.series) > 1:
        ax.legend(fontsize=7, loc="best", frameon=False)
    _mark_boundaries(ax, run)


def draw_ground_track(ax, run, panel):
    for series in panel.series:
        north = series.column.replace("ye", "xe")
        ax.plot(run.columns[series.column], run.columns[north], series.style,
                color=_series_colour(series), lw=1.1, label=series.label)
    ax.plot(run.columns["ye_m"][:1], run.columns["xe_m"][:1], "o", color=RESPONSE_COLOUR,
            ms=4, label="start")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("Eastward coordinate Ye (m)", fontsize=8)
    ax.set_ylabel(panel.ylabel, fontsize=8)
    ax.legend(fontsize=7, loc="best", frameon=False)


def _mark_boundaries(ax, run):
    t0 = run.columns["t_s"][0]
    for span in run.spans:
        if span.start_time_s > t0 + 1e-9:
            ax.axvline(span.start_time_s, color=BOUNDARY_COLOUR, ls=":", lw=0.9)
    if run.failure:
        ax.axvline(run.failure.time_s, color=FAILURE_COLOUR, ls="-", lw=1.0)


def manoeuvre_labels(spans, start_s, end_s, column_width_in):
    """(time, text) of each manoeuvre's label: "index: type", or the index alone where the
    full label would run into the next one."""
    seconds_per_in = (end_s - start_s) / column_width_in if end_s > start_s else 0.0
    labels = []
    for i, span in enumerate(spans):
        text = f"{span.index}: {span.type.replace('_', ' ')}" + (" (failed)" if span.failed
                                                                 else "")
        room_s = (spans[i + 1].start_time_s if i + 1 < len(spans) else end_s) - span.start_time_s
        if len(text) * LABEL_CHAR_WIDTH_IN * seconds_per_in > room_s and i + 1 < len(spans):
            text = str(span.index)
        labels.append((span.start_time_s, text, span.failed))
    return labels


def label_manoeuvres(ax, run, column_width_in):
    """Each manoeuvre's label above the column's top panel, at its start."""
    to_data_x = blended_transform_factory(ax.transData, ax.transAxes)
    start_s, end_s = time_extent(run)
    for time_s, text, failed in manoeuvre_labels(run.spans, start_s, end_s, column_width_in):
        ax.text(time_s, 1.03, text, transform=to_data_x, fontsize=LABEL_FONT_PT, ha="left",
                va="bottom", color=FAILURE_COLOUR if failed else "0.2")


class _Page:
    """Converts the inch layout to figure fractions."""

    def __init__(self, plan, title_lines):
        self.width_in, self.height_in = figure_size_in(plan, title_lines)
        self.top_in = header_height_in(title_lines)  # from the top edge to the first panel
        self.rows = max(plan.rows, 1)

    def rect(self, column_in, top_in, height_in):
        left, right = column_in
        return (left / self.width_in, 1.0 - (top_in + height_in) / self.height_in,
                (right - left) / self.width_in, height_in / self.height_in)

    def slot_top_in(self, row):
        return self.top_in + row * (PANEL_HEIGHT_IN + PANEL_GAP_IN)

    def slots_bottom_in(self, last_row):
        return self.slot_top_in(last_row) + PANEL_HEIGHT_IN


def _ground_track_rect(page, column_in, row, after_time_panel):
    last_row = min(page.rows - 1, max(row + GROUND_TRACK_MAX_ROWS - 1, row))
    top = page.slot_top_in(row) + (TICK_LABELS_IN if after_time_panel else 0.0)
    return page.rect(column_in, top, page.slots_bottom_in(last_row) - top)


def _draw_column(figure, page, run, panels, column_in, heading):
    centre = 0.5 * (column_in[0] + column_in[1]) / page.width_in
    figure.text(centre, 1.0 - (page.top_in - HEADINGS_IN + 0.08) / page.height_in, heading,
                ha="center", va="top", fontsize=10, fontweight="bold")
    time_axes = []
    row = 0
    for panel in panels:
        if panel.time_axis:
            ax = figure.add_axes(page.rect(column_in, page.slot_top_in(row), PANEL_HEIGHT_IN),
                                 sharex=time_axes[0] if time_axes else None)
            draw_time_panel(ax, run, panel)
            time_axes.append(ax)
        else:
            ax = figure.add_axes(_ground_track_rect(page, column_in, row, bool(time_axes)))
            draw_ground_track(ax, run, panel)
        ax.tick_params(labelsize=7.5)
        ax.grid(True, lw=0.3, alpha=0.6)
        row += panel.rows
    for ax in time_axes[:-1]:
        ax.tick_params(labelbottom=False)
    if time_axes:
        time_axes[-1].set_xlabel("Time (s)", fontsize=8)
        label_manoeuvres(time_axes[0], run, column_in[1] - column_in[0])
        start, end = time_extent(run)
        if end > start:
            time_axes[0].set_xlim(start, end)


def render_figure(run, plan, title=None):
    """The whole figure: the left and right columns under one title."""
    text = figure_title(run, title)
    page = _Page(plan, text.count("\n") + 1)
    figure = Figure(figsize=(page.width_in, page.height_in))
    figure.text(0.5, 1.0 - 0.1 / page.height_in, text, ha="center", va="top", fontsize=11,
                color=FAILURE_COLOUR if run.failure else "black")
    _draw_column(figure, page, run, plan.left, LEFT_COLUMN_IN, LEFT_HEADING)
    if plan.right:
        _draw_column(figure, page, run, plan.right, RIGHT_COLUMN_IN, RIGHT_HEADING)
    return figure


def time_extent(run):
    times = run.columns["t_s"]
    return float(np.min(times)), float(np.max(times))
