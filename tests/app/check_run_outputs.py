#!/usr/bin/env python3
"""Flies a scenario with `f111sim run` into a fresh folder and checks what it produced
(not just the exit status): summary.json says the flight completed every manoeuvre of the
scenario; all.csv and the report's subset files are whole (a header, at least two rows, the
same row count, every row the header's width) and end at the last manoeuvre's end time.

usage: check_run_outputs.py F111SIM SCENARIO OUT_DIR
Standard library only (Debian's python3)."""
import csv
import json
import pathlib
import shutil
import subprocess
import sys

SUBSET_FILES = ["all.csv", "long.csv", "lat.csv", "xyz.csv", "mass.csv", "drag.csv"]


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def read_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 3:
        fail(f"{path}: {len(rows)} lines, wanted a header and at least two rows")
    width = len(rows[0])
    for number, row in enumerate(rows[1:], start=2):
        if len(row) != width:
            fail(f"{path}:{number}: {len(row)} fields, the header has {width}")
    return rows


def main():
    app, scenario_path, out_dir = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    shutil.rmtree(out_dir, ignore_errors=True)  # stale outputs must not pass
    run = subprocess.run([app, "run", str(scenario_path), "--out", str(out_dir)],
                         capture_output=True, text=True, timeout=280)
    sys.stdout.write(run.stdout[-2000:])
    sys.stderr.write(run.stderr[-2000:])
    if run.returncode != 0:
        fail(f"exit status {run.returncode}")
    scenario = json.loads(scenario_path.read_text())
    summary = json.loads((out_dir / "summary.json").read_text())
    if summary.get("status") != "ok" or summary.get("failure") is not None:
        fail(f"summary.json status {summary.get('status')!r}, failure {summary.get('failure')!r}")
    flown = summary["manoeuvres"]
    if len(flown) != len(scenario["manoeuvres"]):
        fail(f"{len(flown)} manoeuvres in summary.json, {len(scenario['manoeuvres'])} in the scenario")
    end_s = flown[-1]["end_time_s"]
    if not end_s > 0:
        fail(f"the last manoeuvre ends at {end_s} s")
    counts = {}
    for name in SUBSET_FILES:
        rows = read_rows(out_dir / name)
        counts[name] = len(rows)
        if name == "all.csv":
            time_index = rows[0].index("time_s") if "time_s" in rows[0] else 0
            last_s = float(rows[-1][time_index])
            period_s = 1.0 / scenario.get("output_rate_hz", 10.0)
            if abs(last_s - end_s) > period_s + 1e-6:
                fail(f"all.csv ends at {last_s} s, the flight at {end_s} s")
    if len(set(counts.values())) != 1:
        fail(f"row counts differ between the files: {counts}")
    print(f"ok: {len(flown)} manoeuvres to {end_s:.3f} s, {counts['all.csv'] - 1} samples a file")


if __name__ == "__main__":
    main()
