"""The f111sim-plot command line: argument parsing only; the work is in run.plot_run."""

import argparse
import sys

from .errors import PlotInputError
from .figure import DEFAULT_DPI
from .run import DEFAULT_FORMATS, parse_formats, plot_run

EXIT_OK = 0
EXIT_BAD_INPUT = 2


def build_parser():
    parser = argparse.ArgumentParser(
        prog="f111sim-plot",
        description="Plot an `f111sim run` output folder in the layout of DSTO-RR-0129's "
        "Figures 13-27: aircraft control inputs and response (left), reference trajectories "
        "with the response overlaid (right), manoeuvre boundaries, and the ground track when "
        "the flight turns.")
    parser.add_argument("run_dir", metavar="RUN_DIR", help="folder holding all.csv and "
                        "summary.json (the --out of `f111sim run`)")
    parser.add_argument("--out", metavar="DIR", help="output folder (default: RUN_DIR); "
                        "files are named after RUN_DIR")
    parser.add_argument("--format", default=",".join(DEFAULT_FORMATS),
                        help="comma-separated formats: png, svg, pdf (default: png,svg)")
    parser.add_argument("--title", help="figure title (default: the scenario's title)")
    parser.add_argument("--dpi", type=float, default=DEFAULT_DPI,
                        help=f"raster resolution; the PNG is 11 in wide (default: {DEFAULT_DPI})")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        written = plot_run(args.run_dir, args.out, parse_formats(args.format), args.title,
                           args.dpi)
    except PlotInputError as error:
        print(f"f111sim-plot: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for path in written:
        print(path)
    return EXIT_OK
