"""The installed f111sim package in a moved prefix: it is the one imported,
it uses the prefix's own data, and its trim and Appendix E run equal the
CLI's (end states to 1e-9). Arguments: the moved prefix, the CLI's
summary.json of Appendix E."""

import json
import pathlib
import sys

prefix = pathlib.Path(sys.argv[1]).resolve()
with open(sys.argv[2]) as file:
    expected = json.load(file)

import f111sim  # noqa: E402
import f111sim._paths  # noqa: E402

package = pathlib.Path(f111sim.__file__).resolve()
assert prefix in package.parents, f"imported {package}, not the package under {prefix}"
data_dir = f111sim._paths.installed_data_dir()
assert data_dir is not None and prefix in data_dir.parents, f"data folder {data_dir}"
assert (data_dir / "database" / "aero_windtunnel.json").is_file(), data_dir

trimmed = f111sim.trim(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=400)
worst = 0.0
for key, value in expected["trim"].items():
    if isinstance(value, float):
        worst = max(worst, abs(value - trimmed[key]) / max(1.0, abs(value)))
result = f111sim.run(data_dir / "scenarios" / "appendix_e.json")
assert result.ok, result.failure
for cli_manoeuvre, manoeuvre in zip(expected["manoeuvres"], result.summary["manoeuvres"],
                                    strict=True):
    for key, value in cli_manoeuvre["end_state"].items():
        got = manoeuvre["end_state"][key]
        if value is None or got is None:
            assert value is got, key
            continue
        worst = max(worst, abs(value - got) / max(1.0, abs(value)))
assert worst <= 1e-9, f"largest difference {worst:g}"
print(f"installed f111sim {f111sim.__version__} from {package.parent}: data {data_dir}; "
      f"Appendix E end states and trim equal the CLI's (largest difference {worst:g})")
