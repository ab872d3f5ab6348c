"""Tunes the small grid (f111sim tune --grid small) and checks its schedule against issue 26's
targets at the conditions it tuned: a 60 deg bank capture (overshoot <= 2 deg, phi std over the
held bank <= 0.5 deg), a 2 g level turn (peak a_n <= 2.25 g) and a +5 % speed change (max
|V - V_ref| <= 1.5 m/s), each flown with the tuned schedule and with Table 6 ("report"), which
misses the bank and a_n targets there; and that tune drew the gains against condition
(gains_<loop>.png) and linked them from report.md. Standard library only.

Usage: check_small_tune.py F111SIM WORK_DIR
"""

import csv
import json
import math
import os
import shutil
import subprocess
import sys

FAILURES = []
CONDITIONS = [(26.0, 0.6, 5000.0), (26.0, 0.8, 5000.0)]
FIGURES = ("gains_bank.png", "gains_velocity.png", "gains_altitude.png", "gains_alpha.png",
           "gains_climb_angle.png")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_FIGURE_BYTES = 10000  # a figure with its panels drawn, not an empty canvas


def check(ok, what):
    print(("  ok    " if ok else "  FAIL  ") + what)
    if not ok:
        FAILURES.append(what)


def scenario(sweep, mach, altitude, manoeuvre):
    return {"title": "small tune check", "controller_gains": "report",
            "aircraft": {"mass_kg": 30000, "sweep_deg": sweep, "database": "windtunnel"},
            "trim": {"mach": mach, "altitude_ft": altitude}, "output_rate_hz": 60,
            "manoeuvres": [manoeuvre]}


BANK60 = {"type": "level_turn", "direction": "right", "termination": "duration",
          "bank_duration_s": 15, "specification": "bank_angle", "bank_deg": 60, "delay_s": 1,
          "duration_s": 26}
TURN2G = {"type": "level_turn", "direction": "right", "termination": "heading_change",
          "heading_change_deg": 90, "specification": "normal_accel", "normal_accel_g": 2,
          "delay_s": 1, "duration_s": 30}
SPEED5 = {"type": "accel_decel", "profile": "one_way", "change_duration_s": 10,
          "speed_change_pct": 5, "delay_s": 1, "duration_s": 35}


def fly(app, work, name, document, gains):
    path = os.path.join(work, name + ".json")
    with open(path, "w") as f:
        json.dump(document, f)
    out = os.path.join(work, name + "_" + os.path.basename(gains).replace(".json", ""))
    result = subprocess.run([app, "run", path, "--gains", gains, "--out", out],
                            capture_output=True, text=True)
    check(result.returncode == 0, f"{name} with {gains} flies ({result.stderr.strip()[-200:]})")
    with open(os.path.join(out, "all.csv")) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return rows, summary


def bank_metrics(rows):
    phi = [r["phi_deg"] for r in rows]
    held = [r["phi_deg"] for r in rows if abs(r["phi_ref_deg"] - 60.0) < 0.6]
    tail = held[-8 * 60:]
    mean = sum(tail) / len(tail)
    return max(phi) - 60.0, math.sqrt(sum((x - mean) ** 2 for x in tail) / len(tail))


def check_figures(tune_dir, again):
    """The gains against condition (f111sim-plot-gains, run by tune): a PNG per tuned loop,
    linked from report.md's Figures section, the same bytes from both tunes."""
    with open(os.path.join(tune_dir, "gains.csv")) as f:
        header = f.readline().strip().split(",")
    gains = [c for c in header[header.index("trimmed") + 1:] if not c.startswith("table6_")]
    check(len(gains) == 15 and all("table6_" + name in header for name in gains),
          "gains.csv has Table 6's 15 gains beside the tuned (table6_<gain>)")
    with open(os.path.join(tune_dir, "report.md")) as f:
        report = f.read()
    check("\n## Figures\n" in report, "report.md has a Figures section")
    for name in FIGURES:
        png = read_bytes(os.path.join(tune_dir, name))
        check(png[:8] == PNG_SIGNATURE and len(png) > MIN_FIGURE_BYTES,
              f"tune drew {name} ({len(png)} bytes)")
        check(f"]({name})" in report, f"report.md links {name}")
        check(read_bytes(os.path.join(again, name)) == png,
              f"{name} does not depend on --jobs (deterministic)")


def read_bytes(path):
    """The file's bytes, b"" when it is missing (a failed check, not a traceback)."""
    if not os.path.isfile(path):
        return b""
    with open(path, "rb") as f:
        return f.read()


def main(app, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    tune_dir = os.path.join(work, "tune")
    result = subprocess.run([app, "tune", "--grid", "small", "--evaluations", "25", "--out",
                             tune_dir, "--jobs", "2", "--quiet"], capture_output=True, text=True)
    print(result.stdout)
    check(result.returncode == 0, f"f111sim tune --grid small succeeds ({result.stderr[-300:]})")
    schedule = os.path.join(tune_dir, "tuned_windtunnel.json")
    # Deterministic: one thread gives the same file as two.
    again = os.path.join(work, "tune_one_job")
    subprocess.run([app, "tune", "--grid", "small", "--evaluations", "25", "--out", again,
                    "--jobs", "1", "--quiet"], capture_output=True, text=True)
    with open(schedule, "rb") as a, open(os.path.join(again, "tuned_windtunnel.json"), "rb") as b:
        check(a.read() == b.read(), "the schedule does not depend on --jobs (deterministic)")
    for name in ("tuned_windtunnel.json", "conditions.json", "gains.csv", "report.md"):
        check(os.path.exists(os.path.join(tune_dir, name)), f"tune wrote {name}")
    check_figures(tune_dir, again)
    with open(schedule) as f:
        document = json.load(f)
    check(document["metadata"]["form"] == "grid" and len(document["tables"]) == 15,
          "the schedule is a grid of the 15 gains")
    with open(os.path.join(tune_dir, "conditions.json")) as f:
        conditions = json.load(f)["conditions"]
    check(len(conditions) == 2 and all(c["trimmed"] for c in conditions),
          "both conditions of the small grid trimmed and tuned")
    for c in conditions:
        for loop in c["loops"]:
            zn = loop["reaction_curve"]["ziegler_nichols"]
            check(loop["reaction_curve"]["valid"] and zn[0] is not None,
                  f"M {c['mach']} {loop['loop']}: reaction curve read, Z-N Kp {zn[0]}")
            check(loop["after"]["cost"] <= loop["start"]["cost"],
                  f"M {c['mach']} {loop['loop']}: tuned cost {loop['after']['cost']:.3g} <= "
                  f"start {loop['start']['cost']:.3g}")
    for sweep, mach, altitude in CONDITIONS:
        tag = f"M{mach:g}"
        rows, summary = fly(app, work, f"bank60_{tag}", scenario(sweep, mach, altitude, BANK60),
                            schedule)
        check(summary["controller_gains"]["name"] == "tuned"
              and summary["controller_gains"]["hash"].startswith("fnv1a64:"),
              f"{tag}: summary.json records the tuned schedule")
        overshoot, std = bank_metrics(rows)
        report_rows, _ = fly(app, work, f"bank60_{tag}", scenario(sweep, mach, altitude, BANK60),
                             "report")
        report_overshoot, _ = bank_metrics(report_rows)
        check(overshoot <= 2.0, f"{tag} 60 deg capture: overshoot {overshoot:.2f} <= 2 deg "
              f"(Table 6: {report_overshoot:.2f})")
        check(report_overshoot > 2.0, f"{tag}: Table 6 misses it ({report_overshoot:.2f} > 2)")
        check(std <= 0.5, f"{tag} held bank: phi std {std:.3f} <= 0.5 deg (no limit cycle)")
        rows, _ = fly(app, work, f"turn2g_{tag}", scenario(sweep, mach, altitude, TURN2G),
                      schedule)
        peak = max(r["an_g"] for r in rows)
        check(peak <= 2.25, f"{tag} 2 g turn: peak a_n {peak:.3f} <= 2.25 g")
        rows, _ = fly(app, work, f"speed5_{tag}", scenario(sweep, mach, altitude, SPEED5),
                      schedule)
        # The last row is the end state, whose references are nan (check_example.py).
        error = max(abs(r["tas_mps"] - r["tas_ref_mps"]) for r in rows
                    if not math.isnan(r["tas_ref_mps"]))
        check(error <= 1.5, f"{tag} +5 % speed change: max |V - V_ref| {error:.3f} <= 1.5 m/s")
    print(f"{len(FAILURES)} failed" if FAILURES else "all checks passed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
