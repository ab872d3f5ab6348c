"""Plotting one run folder: read it, choose the panels, draw and save the figure."""

from pathlib import Path

import matplotlib

from .errors import PlotInputError
from .figure import DEFAULT_DPI, SVG_ID_SALT, render_figure
from .panels import choose_panels
from .rundata import load_run

SUPPORTED_FORMATS = ("png", "svg", "pdf")
DEFAULT_FORMATS = ("png", "svg")
# SVG text kept as text (editable, searchable, smaller) rather than outlines,
# and its ids salted with a constant (the same run gives the same file).
SAVE_SETTINGS = {"svg.fonttype": "none", "svg.hashsalt": SVG_ID_SALT}


def parse_formats(text):
    """'png,svg' -> ('png', 'svg'); PlotInputError for anything else."""
    formats = tuple(f.strip().lower() for f in text.split(",") if f.strip())
    unknown = [f for f in formats if f not in SUPPORTED_FORMATS]
    if not formats or unknown:
        raise PlotInputError("--format", f"'{text}' is not allowed: a comma-separated list of "
                             + ", ".join(SUPPORTED_FORMATS))
    return formats


def plot_run(run_dir, out_dir=None, formats=DEFAULT_FORMATS, title=None, dpi=DEFAULT_DPI):
    """Writes <out_dir>/<run name>.<format> for each format; returns the paths written.

    out_dir defaults to the run folder itself.
    """
    if dpi <= 0:
        raise PlotInputError("--dpi", f"{dpi} is not allowed: a positive number")
    run = load_run(run_dir)
    plan = choose_panels(run)
    figure = render_figure(run, plan, title)
    target = Path(out_dir) if out_dir else Path(run_dir)
    target.mkdir(parents=True, exist_ok=True)
    written = []
    for file_format in formats:
        path = target / f"{run.name}.{file_format}"
        # Metadata left out so that the same run gives the same file.
        metadata = {"Date": None} if file_format in ("svg", "pdf") else {"Software": None}
        with matplotlib.rc_context(SAVE_SETTINGS):
            figure.savefig(path, format=file_format, dpi=dpi, metadata=metadata)
        written.append(path)
    return written
