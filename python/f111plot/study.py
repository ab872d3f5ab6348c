"""Figures 30-32 of the §7 velocity bleed-off study (DSTO-RR-0129) from a batch output.

`f111sim batch data/studies/velocity_bleed_off.json --out OUT` flies the cases, writes
OUT/index.csv and the airspeed-loss tables (OUT/airspeed_loss.{csv,md}, computed in C++ from the
matrix's event figures, docs/batch.md) and then runs `f111sim-plot-study OUT`, which calls
study(OUT): it reads OUT/index.csv (case, profile, status, case_id) and each case's all.csv, and
writes OUT/figure30.png/.svg ... figure32, true airspeed (kn) against climb angle (deg).
"""

import csv
import json
from pathlib import Path

KNOTS_PER_MPS = 3600.0 / 1852.0
# Figures 30-32: the cases each shows (Table 19).
FIGURE_CASES = {30: ("1", "2", "3"), 31: ("4", "5", "6"), 32: ("7", "8", "9")}
PROFILE_STYLES = {"A": "-", "B": "--", "C": "-.", "D": ":"}
# The report's axes (Figures 30-32).
GAMMA_AXIS_DEG = (-15.0, 45.0)
TAS_AXIS_KN = (360.0, 660.0)
# Case labels sit this far (kn) above the case's approach speed.
LABEL_OFFSET_KN = 6.0


class StudyError(Exception):
    """The batch output lacks something the study needs."""


def read_case_columns(case_dir, columns):
    """{column: list of floats} of a case's all.csv, read by name."""
    summary = Path(case_dir) / "summary.json"
    try:
        status = json.loads(summary.read_text()).get("status")
    except (OSError, ValueError, AttributeError):
        status = None
    if status == "running":
        raise StudyError(f"{summary}: status running: the case is not committed (its batch is "
                         "still writing it, or was killed; run the batch again)")
    with open(Path(case_dir) / "all.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise StudyError(f"{case_dir}/all.csv has no samples")
    return {c: [float(r[c]) for r in rows] for c in columns}


def read_study_index(out_dir, columns, matrix_name):
    """The rows of OUT/index.csv, checked to have the study matrix's columns."""
    path = Path(out_dir) / "index.csv"
    if not path.is_file():
        raise StudyError(f"{path} is missing: run f111sim batch (or --merge the shards) first")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for column in columns:
        if rows and column not in rows[0]:
            raise StudyError(f"{path} has no column '{column}' (not the {matrix_name} matrix)")
    return rows


def read_history(case_dir):
    """(t_s, tas_mps, gamma_deg) lists of a case's all.csv."""
    history = read_case_columns(case_dir, ("t_s", "tas_mps", "gamma_deg"))
    return history["t_s"], history["tas_mps"], history["gamma_deg"]


def read_index(out_dir):
    """The rows of OUT/index.csv, checked to be the velocity bleed-off matrix's."""
    return read_study_index(out_dir, ("case_id", "case", "profile", "status"), "velocity bleed-off")


def until_first_peak(tas, gamma):
    """The history up to the first climb-angle maximum (the pull-up's climbing part), in kn."""
    peak = max(range(len(gamma)), key=lambda i: gamma[i])
    return [v * KNOTS_PER_MPS for v in tas[:peak + 1]], gamma[:peak + 1]


def plot_figure(number, cases, rows, out_dir, formats):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .figure import save_figure

    fig, ax = plt.subplots(figsize=(7.0, 6.0))
    approach_kn = {}
    for row in rows:
        if row["case"] not in cases or row["status"] != "ok":
            continue
        _, tas, gamma = read_history(Path(out_dir) / row["case_id"])
        v_kn, g = until_first_peak(tas, gamma)
        approach_kn.setdefault(row["case"], v_kn[0])
        ax.plot(g, v_kn, PROFILE_STYLES.get(row["profile"], "-"), color="black",
                linewidth=1.0, label=f"Throttle profile {row['profile']}")
    for case, speed_kn in approach_kn.items():
        ax.annotate(f"Case {case}", (GAMMA_AXIS_DEG[0] + 2.0, speed_kn + LABEL_OFFSET_KN))
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(sorted(zip(labels, handles), key=lambda item: item[0]))
    ax.legend(unique.values(), unique.keys(), loc="lower left")
    ax.set_xlim(*GAMMA_AXIS_DEG)
    ax.set_ylim(*TAS_AXIS_KN)
    ax.set_xlabel("Climb angle (°)")
    ax.set_ylabel("True airspeed (kn)")
    ax.set_title(f"Figure {number}: velocity bleed-off with climb angle during 4g pull-ups, "
                 f"cases {', '.join(cases)}", fontsize=9)
    ax.grid(True, linewidth=0.3)
    written = save_figure(fig, out_dir, f"figure{number}", formats, dpi=120)
    plt.close(fig)
    return written


def study(out_dir, formats=("png", "svg")):
    """Figures 30-32 of a finished batch output; returns the files written."""
    rows = read_index(out_dir)
    written = []
    for number, cases in FIGURE_CASES.items():
        written += plot_figure(number, cases, rows, out_dir, formats)
    return written


def study_main(argv, prog, description, run_study, errors, written_label):
    """The command line of a batch study's plotting script: OUT_DIR [--format]; exit 0 with
    the files written, 2 for a bad output folder (the errors given), 3 without matplotlib."""
    import argparse
    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument("out_dir", help="the batch output folder (holds index.csv)")
    parser.add_argument("--format", default="png,svg", help="figure formats (default png,svg)")
    args = parser.parse_args(argv)
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print(f"{prog}: matplotlib is missing (Debian: apt install python3-matplotlib)")
        return 3
    try:
        written = run_study(args.out_dir, tuple(f for f in args.format.split(",") if f))
    except errors as error:
        print(f"{prog}: {error}")
        return 2
    print(f"{written_label}: {', '.join(str(p) for p in written)}")
    return 0


def main(argv=None):
    return study_main(argv, "f111sim-plot-study",
                      "Figures 30-32 of the §7 velocity bleed-off study from an "
                      "`f111sim batch data/studies/velocity_bleed_off.json` output.",
                      study, (StudyError, OSError, KeyError, ValueError), "Figures")


if __name__ == "__main__":
    raise SystemExit(main())
