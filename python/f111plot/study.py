"""The §7 velocity bleed-off study (DSTO-RR-0129 Table 19, Figures 29-32) from a batch output.

`f111sim batch data/studies/velocity_bleed_off.json --out OUT` flies the cases; then
study(OUT) reads OUT/index.csv and each case's all.csv and summary.json, and writes

  OUT/velocity_bleed_off_table.csv, .md   airspeed lost (kn) at climb angles 15, 30, 45 deg
  OUT/figure30.png/.svg ... figure32       true airspeed (kn) against climb angle (deg)

The airspeed lost at a climb angle is the report's "between the moment the pull-up is
commenced and the time that the aircraft reaches the climb angle": V(tp) - V(gamma), tp the
start of the pull-up manoeuvre (manoeuvre 2). The loss from the trim (approach) speed,
V_trim - V(gamma), is tabulated beside it: for profiles C and D they differ by the speed the
throttle advance 4 s before tp gains. V(gamma) is interpolated linearly between the samples
either side of the first time gamma reaches the angle after tp; a case whose climb angle never
reaches it has no value ("not reached").
"""

import csv
import json
from pathlib import Path

KNOTS_PER_MPS = 3600.0 / 1852.0
CLIMB_ANGLES_DEG = (15.0, 30.0, 45.0)
PULLUP_MANOEUVRE = 2  # manoeuvre 1 is the approach and the tp - 4 s throttle advance
# Figures 30-32: the cases each shows (Table 19).
FIGURE_CASES = {30: ("1", "2", "3"), 31: ("4", "5", "6"), 32: ("7", "8", "9")}
PROFILE_STYLES = {"A": "-", "B": "--", "C": "-.", "D": ":"}
# The report's axes (Figures 30-32).
GAMMA_AXIS_DEG = (-15.0, 45.0)
TAS_AXIS_KN = (360.0, 660.0)
TABLE_NAME = "velocity_bleed_off_table"


class StudyError(Exception):
    """The batch output lacks something the study needs."""


def read_history(case_dir):
    """(t_s, tas_mps, gamma_deg) lists of a case's all.csv."""
    with open(Path(case_dir) / "all.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise StudyError(f"{case_dir}/all.csv has no samples")
    return ([float(r["t_s"]) for r in rows], [float(r["tas_mps"]) for r in rows],
            [float(r["gamma_deg"]) for r in rows])


def pullup_time_s(case_dir):
    """tp: when the pull-up manoeuvre starts (summary.json)."""
    summary = json.loads((Path(case_dir) / "summary.json").read_text())
    for record in summary["manoeuvres"]:
        if record.get("index") == PULLUP_MANOEUVRE:
            return float(record["start_time_s"])
    raise StudyError(f"{case_dir}/summary.json has no pull-up manoeuvre")


def value_at(times, values, time):
    """values linearly interpolated at time (clamped to the ends)."""
    if time <= times[0]:
        return values[0]
    for i in range(1, len(times)):
        if times[i] >= time:
            w = (time - times[i - 1]) / (times[i] - times[i - 1])
            return values[i - 1] + w * (values[i] - values[i - 1])
    return values[-1]


def speed_at_climb_angle(times, tas, gamma, start_time, angle_deg):
    """TAS when gamma first reaches angle_deg at or after start_time; None if never."""
    for i in range(1, len(times)):
        if times[i] < start_time or gamma[i] < angle_deg:
            continue
        if gamma[i - 1] >= angle_deg or times[i - 1] < start_time:
            return tas[i]
        w = (angle_deg - gamma[i - 1]) / (gamma[i] - gamma[i - 1])
        return tas[i - 1] + w * (tas[i] - tas[i - 1])
    return None


def case_losses(case_dir):
    """The study figures of one case: speeds in kn and losses at CLIMB_ANGLES_DEG."""
    times, tas, gamma = read_history(case_dir)
    tp = pullup_time_s(case_dir)
    v_trim = tas[0]
    v_tp = value_at(times, tas, tp)
    row = {"v_trim_kn": v_trim * KNOTS_PER_MPS, "v_tp_kn": v_tp * KNOTS_PER_MPS,
           "gamma_tp_deg": value_at(times, gamma, tp), "gamma_max_deg": max(gamma)}
    for angle in CLIMB_ANGLES_DEG:
        v = speed_at_climb_angle(times, tas, gamma, tp, angle)
        key = f"{angle:g}"
        row[f"loss_{key}_kn"] = None if v is None else (v_tp - v) * KNOTS_PER_MPS
        row[f"loss_from_trim_{key}_kn"] = None if v is None else (v_trim - v) * KNOTS_PER_MPS
    return row


def read_index(out_dir):
    path = Path(out_dir) / "index.csv"
    if not path.is_file():
        raise StudyError(f"{path} is missing: run f111sim batch (or --merge the shards) first")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for column in ("case_id", "case", "profile", "status"):
        if rows and column not in rows[0]:
            raise StudyError(f"{path} has no column '{column}' (not the velocity bleed-off matrix)")
    return rows


def table_rows(out_dir):
    """One row per case of the index: case, profile, status and case_losses (ok cases)."""
    rows = []
    for entry in read_index(out_dir):
        row = {"case": entry["case"], "profile": entry["profile"], "case_id": entry["case_id"],
               "status": entry["status"], "reason": entry.get("reason", "")}
        if entry["status"] == "ok":
            row.update(case_losses(Path(out_dir) / entry["case_id"]))
        rows.append(row)
    rows.sort(key=lambda r: (int(r["case"]), r["profile"]))
    return rows


TABLE_COLUMNS = (["case", "profile", "status", "v_trim_kn", "v_tp_kn", "gamma_tp_deg",
                  "gamma_max_deg"]
                 + [f"loss_{a:g}_kn" for a in CLIMB_ANGLES_DEG]
                 + [f"loss_from_trim_{a:g}_kn" for a in CLIMB_ANGLES_DEG])


def cell(value, digits=1):
    if value is None:
        return "not reached"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def write_table(rows, out_dir):
    out_dir = Path(out_dir)
    with open(out_dir / f"{TABLE_NAME}.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(TABLE_COLUMNS)
        for row in rows:
            writer.writerow(["" if row.get(c) is None and row["status"] != "ok"
                             else cell(row.get(c), 3) for c in TABLE_COLUMNS])
    header = ("| case | profile | V_trim kn | V(tp) kn | "
              + " | ".join(f"lost by {a:g}° kn" for a in CLIMB_ANGLES_DEG)
              + " | " + " | ".join(f"V_trim − V({a:g}°) kn" for a in CLIMB_ANGLES_DEG) + " |")
    lines = [header, "|" + "---|" * (4 + 2 * len(CLIMB_ANGLES_DEG))]
    for row in rows:
        if row["status"] != "ok":
            lines.append(f"| {row['case']} | {row['profile']} | failed: {row['reason']} |")
            continue
        cells = [row["case"], row["profile"], cell(row["v_trim_kn"]), cell(row["v_tp_kn"])]
        cells += [cell(row[f"loss_{a:g}_kn"]) for a in CLIMB_ANGLES_DEG]
        cells += [cell(row[f"loss_from_trim_{a:g}_kn"]) for a in CLIMB_ANGLES_DEG]
        lines.append("| " + " | ".join(cells) + " |")
    (out_dir / f"{TABLE_NAME}.md").write_text("\n".join(lines) + "\n")


def until_first_peak(times, tas, gamma):
    """The history up to the first climb-angle maximum (the pull-up's climbing part)."""
    peak = max(range(len(gamma)), key=lambda i: gamma[i])
    return [v * KNOTS_PER_MPS for v in tas[:peak + 1]], gamma[:peak + 1]


def plot_figures(rows, out_dir, formats=("png", "svg")):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for number, cases in FIGURE_CASES.items():
        fig, ax = plt.subplots(figsize=(7.0, 6.0))
        for row in rows:
            if row["case"] not in cases or row["status"] != "ok":
                continue
            times, tas, gamma = read_history(Path(out_dir) / row["case_id"])
            v_kn, g = until_first_peak(times, tas, gamma)
            ax.plot(g, v_kn, PROFILE_STYLES.get(row["profile"], "-"), color="black",
                    linewidth=1.0, label=f"Throttle profile {row['profile']}")
        for case in cases:
            trim = [r["v_trim_kn"] for r in rows if r["case"] == case and r["status"] == "ok"]
            if trim:
                ax.annotate(f"Case {case}", (GAMMA_AXIS_DEG[0] + 2.0, trim[0] + 6.0))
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
        for fmt in formats:
            path = Path(out_dir) / f"figure{number}.{fmt}"
            fig.savefig(path, dpi=120)
            written.append(path)
        plt.close(fig)
    return written


def study(out_dir, formats=("png", "svg")):
    """Table and figures of a finished batch output; returns the table rows."""
    rows = table_rows(out_dir)
    write_table(rows, out_dir)
    plot_figures(rows, out_dir, formats)
    return rows


def main(argv=None):
    import argparse
    parser = argparse.ArgumentParser(
        description="Figures 30-32 and the airspeed-loss table of the §7 velocity bleed-off "
                    "study from an `f111sim batch data/studies/velocity_bleed_off.json` output.")
    parser.add_argument("out_dir", help="the batch output folder (holds index.csv)")
    parser.add_argument("--format", default="png,svg", help="figure formats (default png,svg)")
    args = parser.parse_args(argv)
    try:
        rows = study(args.out_dir, tuple(f for f in args.format.split(",") if f))
    except (StudyError, OSError, KeyError, ValueError) as error:
        print(f"f111sim-plot-study: {error}")
        return 2
    failed = [r for r in rows if r["status"] != "ok"]
    print(f"{len(rows)} cases ({len(failed)} failed); table {args.out_dir}/{TABLE_NAME}.md, "
          f"figures {args.out_dir}/figure30..32")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
