"""f111sim for Python: trim, fly scenarios, validate them and run matrices
on the C++ library (docs/python.md).

    import f111sim
    result = f111sim.run("data/scenarios/appendix_e.json")
    result.columns["altitude_m"]          # a NumPy array per all.csv column
"""

from . import _paths

_paths.point_library_at_installed_data()

from ._f111sim import (  # noqa: E402  (after the data folder is known)
    ALL_COLUMNS,
    ComputationError,
    Database,
    InputError,
    Problem,
    TrimError,
    __version__,
)
from ._api import batch, run, trim, validate  # noqa: E402
from ._flight import Flight  # noqa: E402
from ._results import BatchResult, Fields, RunResult, TrimResult  # noqa: E402

__all__ = [
    "ALL_COLUMNS",
    "BatchResult",
    "ComputationError",
    "Database",
    "Fields",
    "Flight",
    "InputError",
    "Problem",
    "RunResult",
    "TrimError",
    "TrimResult",
    "__version__",
    "batch",
    "run",
    "trim",
    "validate",
]
