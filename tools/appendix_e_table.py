"""Every quantity Appendix E prints, the report's value, ours at c5875b5 (before issue 14) and
ours now, as the markdown table of docs/database.md ("Appendix E, printed and ours").

Usage: appendix_e_table.py F111SIM SCENARIO WORK_DIR               print the table
       appendix_e_table.py F111SIM SCENARIO WORK_DIR --check DOC   exit 1 unless DOC holds it

Flies SCENARIO (data/scenarios/appendix_e.json) with `F111SIM run` into WORK_DIR and reads the
trim (the first row of all.csv) and the two end states of summary.json. Standard library only.
"""

import csv
import json
import os
import subprocess
import sys

MARKER = "appendix_e_table"

# (key, label, unit, decimals): Appendix E's order and its printed precision.
QUANTITIES = [
    ("stick_lon", "longitudinal stick", "", 5), ("throttle", "thrust lever", "", 5),
    ("elevator_deg", "elevator", "deg", 5), ("thrust_N", "thrust", "N", 3),
    ("alpha_deg", "α", "deg", 5), ("beta_deg", "β", "deg", 5), ("tas_mps", "V", "m/s", 3),
    ("p_radps", "p", "rad/s", 5), ("q_radps", "q", "rad/s", 5), ("r_radps", "r", "rad/s", 5),
    ("phi_deg", "φ", "deg", 3), ("theta_deg", "θ", "deg", 3), ("psi_deg", "ψ", "deg", 3),
    ("xe_m", "Xe", "m", 1), ("ye_m", "Ye", "m", 1), ("h_ft", "altitude", "ft", 1),
]

REPORT = {
    "trim": [0.0, 3.08215, 0.60120, 40120.492, 2.35325, 0.0, 237.744, 0.0, 0.0, 0.0, 0.0, 2.353,
             0.0, 0.0, 0.0, 400.0],
    "end of manoeuvre 1 (29.9833 s)": [0.00010, 3.06828, 0.62699, 40656.422, 2.32650, 0.02825,
                                       237.746, 0.00507, 0.00013, 0.00223, 0.538, 2.422, 105.039,
                                       2288.1, 4824.8, 395.8],
    "end of manoeuvre 2 (79.9667 s)": [0.00003, 3.05732, 0.51638, 38030.055, 2.45942, 0.00325,
                                       237.748, 0.00022, -0.00001, 0.00009, 0.123, 2.465, 54.395,
                                       5316.1, 15339.7, "240?.8"],
}

# Ours at c5875b5, the commit issue 14 was measured on (the same flight, the same rounding).
BEFORE = {
    "trim": [0.0, 3.07849, 0.58341, 40111.699, 2.35624, 0.0, 237.736, 0.0, 0.0, 0.0, 0.0, 2.356,
             0.0, 0.0, 0.0, 400.0],
    "end of manoeuvre 1 (29.9833 s)": [0.00085, 4.38871, 0.57872, 45941.741, 2.36395, 0.00096,
                                       235.518, 0.00803, -0.00034, -0.00146, -1.833, 2.446,
                                       122.359, 1324.3, 4676.3, 397.0],
    "end of manoeuvre 2 (79.9667 s)": [0.00026, 4.53036, 0.53222, 52068.423, 2.55402, 0.00024,
                                       234.279, 0.00024, -0.00026, -0.00015, -0.213, 2.561,
                                       65.292, 1733.6, 15346.7, 2396.8],
}


def fly(f111sim, scenario, work_dir):
    out = os.path.join(work_dir, "appendix_e")
    run = subprocess.run([f111sim, "run", scenario, "--out", out], capture_output=True, text=True,
                         check=False)
    if run.returncode != 0:
        sys.exit(f"{f111sim} run {scenario} failed ({run.returncode}):\n{run.stdout}{run.stderr}")
    with open(os.path.join(out, "all.csv"), newline="") as f:
        first = {k: float(v) for k, v in next(csv.DictReader(f)).items()}
    with open(os.path.join(out, "summary.json")) as f:
        ends = [m["end_state"] for m in json.load(f)["manoeuvres"]]
    return {"trim": first, "end of manoeuvre 1 (29.9833 s)": ends[0],
            "end of manoeuvre 2 (79.9667 s)": ends[1]}


def text(value, decimals):
    if isinstance(value, str):
        return value
    rounded = round(value, decimals)
    return f"{0.0 if rounded == 0.0 else rounded:.{decimals}f}"


def table(now):
    lines = ["| block | quantity | report | ours before (c5875b5) | ours now |",
             "|---|---|---:|---:|---:|"]
    for block, printed in REPORT.items():
        for i, (key, label, unit, decimals) in enumerate(QUANTITIES):
            name = f"{label} ({unit})" if unit else label
            lines.append(f"| {block} | {name} | {text(printed[i], decimals)} | "
                         f"{text(BEFORE[block][i], decimals)} | "
                         f"{text(now[block][key], decimals)} |")
    return "\n".join(lines) + "\n"


def section(doc):
    with open(doc) as f:
        body = f.read()
    begin, end = f"<!-- BEGIN GENERATED: {MARKER} -->\n", f"<!-- END GENERATED: {MARKER} -->"
    if begin not in body or end not in body:
        sys.exit(f"{doc}: markers for {MARKER} not found")
    return body.split(begin, 1)[1].split(end, 1)[0]


def main(argv):
    if len(argv) not in (4, 6) or (len(argv) == 6 and argv[4] != "--check"):
        print(__doc__)
        return 2
    generated = table(fly(argv[1], argv[2], argv[3]))
    if len(argv) == 4:
        sys.stdout.write(generated)
        return 0
    if section(argv[5]) != generated:
        print(f"{argv[5]}: the Appendix E table is out of date; run "
              "scripts/update-generated-docs.sh. It should read:\n" + generated)
        return 1
    print(f"{argv[5]}: the Appendix E table is current")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
