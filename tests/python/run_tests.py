"""Runs tests/python with pytest when it is installed, else with unittest.

pytest's exit status 5 (no tests collected) is a failure here: a suite that
collects nothing must not pass.
"""

import pathlib
import sys
import unittest

HERE = pathlib.Path(__file__).resolve().parent


def main():
    try:
        import pytest
    except ImportError:
        suite = unittest.defaultTestLoader.discover(str(HERE), pattern="test_*.py")
        result = unittest.TextTestRunner(verbosity=2).run(suite)
        return 0 if result.wasSuccessful() and result.testsRun > 0 else 1
    status = pytest.main(["-v", "-p", "no:cacheprovider", str(HERE)])
    if status == 5:
        print("run_tests: pytest collected no tests", file=sys.stderr)
        return 1
    return int(status)


if __name__ == "__main__":
    sys.exit(main())
