"""CTest: plot one `f111sim run` folder with scripts/f111sim-plot and check the files.

check_scenario_plot.py SOURCE_DIR RUN_DIR OUT_DIR
Checks: exit 0; PNG signature, > 20 kB, width and height as the layout and
--dpi request; SVG parses as XML and holds one axes group a panel; the panels
follow from what the scenario flies (turns -> bank, heading, ground track;
longitudinal only -> none of them).
"""

import math
import struct
import subprocess
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 20_000
REQUESTED_DPI = 90
SVG_NS = "{http://www.w3.org/2000/svg}"
LONGITUDINAL_TYPES = {"throttle_step", "accel_decel", "pushover_pullup", "pullup",
                      "altitude_change", "dive_climb"}
TURNING_TYPES = {"level_turn", "alpha_turn", "altitude_change_turn", "hook_turn"}


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def png_size(path):
    data = path.read_bytes()
    if data[:8] != PNG_SIGNATURE:
        fail(f"{path} does not start with the PNG signature")
    if len(data) <= MIN_PNG_BYTES:
        fail(f"{path} is only {len(data)} bytes (expected > {MIN_PNG_BYTES})")
    # IHDR is the first chunk: length, b"IHDR", width, height (big-endian).
    if data[12:16] != b"IHDR":
        fail(f"{path} has no IHDR chunk first")
    return struct.unpack(">II", data[16:24])


def svg_axes_count(path):
    root = ElementTree.parse(path).getroot()
    return sum(1 for g in root.iter(f"{SVG_NS}g")
               if g.get("id", "").startswith("axes_") and g.get("id")[5:].isdigit())


def check_panels_follow_scenario(run, plan):
    types = {span.type for span in run.spans}
    keys = set(plan.keys())
    if types & TURNING_TYPES:
        for key in ("bank", "heading", "ground_track", "stick_lat"):
            if key not in keys:
                fail(f"a turning flight ({sorted(types)}) has no {key} panel: {sorted(keys)}")
    elif types <= LONGITUDINAL_TYPES:
        for key in ("bank", "heading", "ground_track", "stick_lat"):
            if key in keys:
                fail(f"a wings-level flight ({sorted(types)}) has a {key} panel")


def main():
    source_dir, run_dir, out_dir = (Path(a) for a in sys.argv[1:4])
    script = source_dir / "scripts" / "f111sim-plot"
    result = subprocess.run([str(script), str(run_dir), "--out", str(out_dir), "--format",
                             "png,svg", "--dpi", str(REQUESTED_DPI)], capture_output=True,
                            text=True)
    if result.returncode != 0:
        fail(f"f111sim-plot exited {result.returncode}: {result.stderr}")

    sys.path.insert(0, str(source_dir / "python"))
    from f111plot.figure import run_figure_size_in
    from f111plot.panels import choose_panels
    from f111plot.rundata import load_run

    run = load_run(run_dir)
    plan = choose_panels(run)
    check_panels_follow_scenario(run, plan)
    name = run_dir.resolve().name
    width_in, height_in = run_figure_size_in(run, plan)
    # Agg truncates the figure's size in pixels to whole pixels.
    expected = tuple(math.floor(v * REQUESTED_DPI + 1e-9) for v in (width_in, height_in))
    size = png_size(out_dir / f"{name}.png")
    if size != expected:
        fail(f"PNG is {size[0]}x{size[1]} px, expected {expected[0]}x{expected[1]}")
    axes = svg_axes_count(out_dir / f"{name}.svg")
    if axes != plan.panel_count() or axes < 4:
        fail(f"SVG has {axes} axes, the layout {plan.panel_count()} panels {plan.keys()}")
    print(f"{name}: {size[0]}x{size[1]} px, {axes} panels {plan.keys()}")


if __name__ == "__main__":
    main()
