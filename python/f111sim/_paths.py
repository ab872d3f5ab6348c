"""Where the shipped data is for an installed package.

`cmake --install` puts _installed.py beside this file (not in the build tree), with the data
folder relative to the package, so that a moved prefix still finds its own
data. The library reads F111_DATA_DIR before anything else
(f111/common/data_path.h), so an installed package sets it on import unless
the user already has; a package in the build tree leaves it alone (the
library then uses the source tree's data/).
"""

import os
import pathlib


def installed_data_dir():
    """The installed data folder, or None when running from the build tree."""
    try:
        from . import _installed
    except ImportError:
        return None
    return (pathlib.Path(__file__).resolve().parent / _installed.DATA_DIR_RELATIVE).resolve()


def point_library_at_installed_data():
    if os.environ.get("F111_DATA_DIR"):
        return
    data_dir = installed_data_dir()
    if data_dir is not None:
        os.environ["F111_DATA_DIR"] = str(data_dir)
