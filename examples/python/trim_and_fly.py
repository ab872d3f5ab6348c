"""f111sim from Python, notebook style (each `# %%` is a cell).

A trim sweep over Mach number at 400 ft, then the report's Appendix E
first manoeuvre (a 3 g right level turn) flown from a dict and plotted.
Run with the package on PYTHONPATH (docs/python.md):

    python3 examples/python/trim_and_fly.py --out figures
"""

# %% Setup: headless matplotlib, the output folder.
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import f111sim  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="figures", help="folder for the PNGs (created)")
out = pathlib.Path(parser.parse_args().out)
out.mkdir(parents=True, exist_ok=True)

# %% Trim sweep: angle of attack, stabilator and throttle against Mach.
# One database, loaded once and shared by every trim. A condition with no
# equilibrium raises TrimError saying why; those points are left out.
database = f111sim.Database("windtunnel")
machs, trims = [], []
for mach in np.linspace(0.3, 1.1, 17):
    try:
        trims.append(f111sim.trim(mass_kg=30000, sweep_deg=26, mach=mach, altitude_ft=400,
                                  database=database))
        machs.append(mach)
    except f111sim.TrimError as error:
        print(f"Mach {mach:.2f}: no trim ({error.status}): {error.message}")
fig, axes = plt.subplots(3, 1, sharex=True, figsize=(6, 7))
for ax, key, label in zip(axes, ("alpha_deg", "elevator_deg", "throttle"),
                          ("α (deg)", "δe (deg)", "throttle lever")):
    ax.plot(machs, [t[key] for t in trims], marker="o")
    ax.set_ylabel(label)
    ax.grid(True)
axes[-1].set_xlabel("Mach")
axes[0].set_title("Trim at 30 000 kg, 26° sweep, 400 ft (wind-tunnel database)")
fig.tight_layout()
fig.savefig(out / "trim_sweep.png", dpi=100)
print(f"trim sweep: α from {trims[0].alpha_deg:.2f}° at Mach {machs[0]:.2f} "
      f"to {trims[-1].alpha_deg:.2f}° at Mach {machs[-1]:.2f}")

# %% A manoeuvre: Appendix E's 3 g right level turn, as a dict.
scenario = {
    "title": "3 g level turn (Appendix E, manoeuvre 1)",
    "aircraft": {"mass_kg": 30000, "sweep_deg": 26, "database": "windtunnel"},
    "trim": {"mach": 0.7, "altitude_ft": 400},
    "manoeuvres": [{"type": "level_turn", "direction": "right", "termination": "duration",
                    "bank_duration_s": 18, "specification": "normal_accel",
                    "normal_accel_g": 3, "delay_s": 2, "duration_s": 30}],
}
problems = f111sim.validate(scenario)
assert not problems, problems
result = f111sim.run(scenario)
c = result.columns  # NumPy arrays keyed like all.csv
print(f"level turn: {result.status}, {len(c.t_s)} samples, peak {c.an_g.max():.2f} g, "
      f"heading {c.heading_deg[-1]:.0f}° after {c.t_s[-1]:.0f} s")

# %% Plot it: bank and normal acceleration against their references, altitude held.
fig, axes = plt.subplots(3, 1, sharex=True, figsize=(6, 7))
for ax, name, reference, label in ((axes[0], "phi_deg", "phi_ref_deg", "φ (deg)"),
                                   (axes[1], "an_g", "an_ref_g", "an (g)"),
                                   (axes[2], "h_ft", "h_ref_ft", "altitude (ft)")):
    ax.plot(c.t_s, c[name], label="response")
    ax.plot(c.t_s, c[reference], "--", label="reference")
    ax.set_ylabel(label)
    ax.grid(True)
axes[0].legend()
axes[-1].set_xlabel("time (s)")
axes[0].set_title(scenario["title"])
fig.tight_layout()
fig.savefig(out / "level_turn.png", dpi=100)
print(f"figures in {out}")
