"""Where the shipped data is for the package.

`cmake --install` puts _installed.py beside this file, with the data folder
relative to the package, so that a moved prefix still finds its own data; the
build tree's package has one too, naming the build tree's share/f111sim (the
build tree is laid out as an install is). The library reads F111_DATA_DIR
before anything else (f111/common/data_path.h), so the package sets it on
import unless the user already has, and only if that folder holds database/:
without it (a prefix whose data was removed) the library falls back to its
built-in database (Database.source says "built-in").
"""

import os
import pathlib


def installed_data_dir():
    """The data folder _installed.py names, or None without one."""
    try:
        from . import _installed
    except ImportError:
        return None
    return (pathlib.Path(__file__).resolve().parent / _installed.DATA_DIR_RELATIVE).resolve()


def point_library_at_installed_data():
    if os.environ.get("F111_DATA_DIR"):
        return
    data_dir = installed_data_dir()
    if data_dir is not None and (data_dir / "database").is_dir():
        os.environ["F111_DATA_DIR"] = str(data_dir)
