"""f111plot: report-style figures of f111sim run folders (DSTO-RR-0129 Figures 13-27 layout).

plot_run(run_dir, ...) is the entry point; rundata reads a run folder, panels
chooses the layout, figure draws it. study.py (the §7 case study) builds on these.
"""

from .errors import PlotInputError
from .run import plot_run

__all__ = ["PlotInputError", "plot_run"]
