"""The package's functions, over the compiled module _f111sim."""

import numbers
import os
import tempfile

from . import _f111sim
from ._results import BatchResult, LinearModel, RunResult, TrimResult


def _call(public, native, *args, **kwargs):
    """native(*args, **kwargs), a TypeError for a wrong argument type naming
    the public function, not the compiled module's private one."""
    try:
        return native(*args, **kwargs)
    except TypeError as error:
        message = str(error).replace(f"{native.__name__}(", f"f111sim.{public}(")
        raise TypeError(message) from None


def _condition(mass_kg, sweep_deg, altitude_ft, mach, tas_mps, drag_index, turn_g,
               turn_rate_degps, bank_deg, pullup_g, gamma_deg, sideslip_deg):
    return {"mass_kg": mass_kg, "sweep_deg": sweep_deg, "altitude_ft": altitude_ft, "mach": mach,
            "tas_mps": tas_mps, "drag_index": drag_index, "turn_g": turn_g,
            "turn_rate_degps": turn_rate_degps, "bank_deg": bank_deg, "pullup_g": pullup_g,
            "gamma_deg": gamma_deg, "sideslip_deg": sideslip_deg}


def trim(*, mass_kg, sweep_deg, altitude_ft, mach=None, tas_mps=None, database="windtunnel",
         drag_index=0.0, data_dir=None, turn_g=None, turn_rate_degps=None, bank_deg=None,
         pullup_g=None, gamma_deg=0.0, sideslip_deg=None):
    """Trims in steady flight (report §2.4; docs/trim.md) as `f111sim trim`
    does, with the same keywords in the same units: at Mach `mach` or true
    airspeed `tas_mps` (exactly one), wings level by default, or a steady
    coordinated turn given by one of `turn_g` (load factor normal to the
    flight path, g; negative turns left), `turn_rate_degps` or `bank_deg`;
    a wings-level pull-up at `pullup_g`; a climb or descent at `gamma_deg`
    (with a turn or sideslip too, not with a pull-up); a steady-heading
    sideslip at `sideslip_deg`. `database` is a variant name ("windtunnel",
    "flighttest") read from `data_dir` (default: the shipped data) or an
    f111sim.Database. Returns a TrimResult with every key of `f111sim trim
    --json`. Raises InputError for a bad argument: NaN or infinity, a number
    outside the trim's limits (the CLI's "out of range"), both or neither
    speed, two motions at once; TrimError (status, message, summary) when
    there is no equilibrium."""
    condition = _condition(mass_kg, sweep_deg, altitude_ft, mach, tas_mps, drag_index, turn_g,
                           turn_rate_degps, bank_deg, pullup_g, gamma_deg, sideslip_deg)
    native = _call("trim", _f111sim._trim, condition, database=database, data_dir=data_dir)
    return TrimResult(native)


def linearize(*, mass_kg, sweep_deg, altitude_ft, mach=None, tas_mps=None,
              database="windtunnel", drag_index=0.0, data_dir=None, turn_g=None,
              turn_rate_degps=None, bank_deg=None, pullup_g=None, gamma_deg=0.0,
              sideslip_deg=None, states="rigid-body", category="A"):
    """Trims as trim() does (the same keywords), linearises the full model
    about the trim and returns a LinearModel: A, B, C, D as NumPy arrays,
    the state, input and output names and units, the modes and the
    MIL-F-8785C flying qualities, exactly what `f111sim linearize --json`
    prints (docs/linearize.md). `states` is "rigid-body" (the bare
    airframe, surfaces as inputs; the default), "full", "longitudinal" or
    "lateral"; `category` the flight phase category "A", "B" or "C"."""
    condition = _condition(mass_kg, sweep_deg, altitude_ft, mach, tas_mps, drag_index, turn_g,
                           turn_rate_degps, bank_deg, pullup_g, gamma_deg, sideslip_deg)
    native = _call("linearize", _f111sim._linearize, condition, database=database,
                   data_dir=data_dir, states=states, category=category)
    return LinearModel(native)


def run(scenario, out=None, *, data_dir=None, rate_hz=None, gains=None):
    """Flies a scenario: a path to a scenario file or a dict of the same
    JSON. With `out` the usual files (all.csv, the subset files,
    summary.json) are written there as `f111sim run --out` writes them.
    `data_dir` overrides the folder holding database/, `rate_hz` the
    simulation rate, `gains` the scenario's "controller_gains" ("report",
    "tuned" or a schedule file; docs/gain_schedules.md). A flight that fails part-way returns normally with
    status "failed" (the samples up to the failure kept); Ctrl-C raises
    KeyboardInterrupt (with `out`, summary.json says "interrupted")."""
    native = _call("run", _f111sim._run, scenario, out=out, data_dir=data_dir, rate_hz=rate_hz,
                   gains=None if gains is None else os.fspath(gains))
    return RunResult(native["summary"], native["columns"], _f111sim.ALL_COLUMNS,
                     None if out is None else os.fspath(out))


def validate(scenario):
    """Every problem of a scenario (path or dict) as f111sim.Problem
    (pointer, message, allowed, line, column; str() is the line `f111sim
    validate` prints); an empty list when it is valid."""
    return list(_f111sim._validate(scenario))


def _check_jobs(jobs):
    """An int, as the CLI's --jobs; a float (NaN, 2.5, even 2.0) is refused
    as bad input rather than truncated."""
    if isinstance(jobs, bool) or not isinstance(jobs, numbers.Integral):
        _f111sim._argument_error("batch", "jobs", repr(jobs), "an int, 0 (every core) to 1024")


def batch(matrix, jobs=0, *, out=None, data_dir=None):
    """Runs a scenario matrix (docs/batch.md; a path or a dict) with `jobs`
    threads (0: every core). Each case's files go to out/<case id>/ and the
    index to out/index.csv; without `out` a temporary folder is used and
    removed. Returns a BatchResult (index as a structured array,
    to_pandas())."""
    _check_jobs(jobs)
    if out is not None:
        native = _call("batch", _f111sim._batch, matrix, out=out, jobs=jobs, data_dir=data_dir)
        return BatchResult(native["columns"], native["wall_time_s"], os.fspath(out))
    with tempfile.TemporaryDirectory(prefix="f111sim-batch-") as folder:
        native = _call("batch", _f111sim._batch, matrix, out=folder, jobs=jobs, data_dir=data_dir)
    return BatchResult(native["columns"], native["wall_time_s"], None)
