"""The package's functions, over the compiled module _f111sim."""

import os
import tempfile

from . import _f111sim
from ._results import BatchResult, RunResult, TrimResult


def _call(public, native, *args, **kwargs):
    """native(*args, **kwargs), a TypeError for a wrong argument type naming
    the public function, not the compiled module's private one."""
    try:
        return native(*args, **kwargs)
    except TypeError as error:
        message = str(error).replace(f"{native.__name__}(", f"f111sim.{public}(")
        raise TypeError(message) from None


def trim(*, mass_kg, sweep_deg, altitude_ft, mach=None, tas_mps=None, database="windtunnel",
         drag_index=0.0, data_dir=None):
    """Trims in steady wings-level flight (report §2.4) at Mach `mach` or
    true airspeed `tas_mps` (exactly one). `database` is a variant name
    ("windtunnel", "flighttest") read from `data_dir` (default: the shipped
    data) or an f111sim.Database. Returns a TrimResult with every key of
    `f111sim trim --json`; raises TrimError (status, message, summary) when
    there is no equilibrium and InputError for a bad argument."""
    native = _call("trim", _f111sim._trim, mass_kg=mass_kg, sweep_deg=sweep_deg, mach=mach,
                   tas_mps=tas_mps, altitude_ft=altitude_ft, database=database,
                   drag_index=drag_index, data_dir=data_dir)
    return TrimResult(native)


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


def batch(matrix, jobs=0, *, out=None, data_dir=None):
    """Runs a scenario matrix (docs/batch.md; a path or a dict) with `jobs`
    threads (0: every core). Each case's files go to out/<case id>/ and the
    index to out/index.csv; without `out` a temporary folder is used and
    removed. Returns a BatchResult (index as a structured array,
    to_pandas())."""
    if out is not None:
        native = _call("batch", _f111sim._batch, matrix, out=out, jobs=jobs, data_dir=data_dir)
        return BatchResult(native["columns"], native["wall_time_s"], os.fspath(out))
    with tempfile.TemporaryDirectory(prefix="f111sim-batch-") as folder:
        native = _call("batch", _f111sim._batch, matrix, out=folder, jobs=jobs, data_dir=data_dir)
    return BatchResult(native["columns"], native["wall_time_s"], None)
