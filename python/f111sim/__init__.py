"""f111sim for Python: trim, fly scenarios, validate them and run matrices
on the C++ library (docs/python.md).

    >>> import f111sim
    >>> result = f111sim.run("data/scenarios/appendix_e.json")  # from the source tree
    >>> result.status
    'ok'
    >>> len(result.columns["h_ft"]) == len(result.columns["t_s"])  # an array per all.csv column
    True
    >>> trimmed = f111sim.trim(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=10000,
    ...                        turn_g=2)
    >>> round(trimmed.phi_deg, 1)
    60.2
    >>> model = f111sim.linearize(mass_kg=30000, sweep_deg=26, mach=0.7, altitude_ft=10000)
    >>> model.A.shape == (len(model.state_names), len(model.state_names))
    True

(tests/python runs these lines as a doctest.)
"""

from . import _paths

_paths.point_library_at_installed_data()

from ._f111sim import (  # noqa: E402  (after the data folder is known)
    ALL_COLUMNS,
    ComputationError,
    Database,
    FlightSnapshot,
    InputError,
    Problem,
    TrimError,
    __version__,
)
from ._api import batch, linearize, run, trim, validate  # noqa: E402
from ._flight import Flight  # noqa: E402
from ._results import BatchResult, Fields, LinearModel, RunResult, TrimResult  # noqa: E402

__all__ = [
    "ALL_COLUMNS",
    "BatchResult",
    "ComputationError",
    "Database",
    "Fields",
    "Flight",
    "FlightSnapshot",
    "InputError",
    "LinearModel",
    "Problem",
    "RunResult",
    "TrimError",
    "TrimResult",
    "__version__",
    "batch",
    "linearize",
    "run",
    "trim",
    "validate",
]
