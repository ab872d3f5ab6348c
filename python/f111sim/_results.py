"""Result types of f111sim's functions."""

import collections.abc
import difflib


class Fields(collections.abc.Mapping):
    """A read-only mapping whose unknown names fail loudly: a KeyError (or
    AttributeError for attribute access) naming the closest known ones."""

    def __init__(self, values, what):
        self._values = dict(values)
        self._what = what

    def __getitem__(self, name):
        try:
            return self._values[name]
        except KeyError:
            raise KeyError(self._unknown(name)) from None

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self._values[name]
        except KeyError:
            raise AttributeError(self._unknown(name)) from None

    def __iter__(self):
        return iter(self._values)

    def __len__(self):
        return len(self._values)

    def __repr__(self):
        return f"Fields({self._what}: {', '.join(self._values)})"

    def __dir__(self):
        return list(self._values)

    def _unknown(self, name):
        close = difflib.get_close_matches(str(name), self._values, n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        return f"unknown {self._what} {name!r}{hint} (known: {', '.join(self._values)})"


class TrimResult(Fields):
    """A converged trim: every key of `f111sim trim --json` (result["alpha_deg"]
    or result.alpha_deg), brief_report() and full_report()."""

    def __init__(self, native):
        super().__init__(native.to_dict(), "trim key")
        self._native = native

    def brief_report(self):
        """The report's Appendix E trim block (`f111sim trim`)."""
        return self._native.brief_report()

    def full_report(self):
        """The brief report with the iterations and residuals (`f111sim trim --full`)."""
        return self._native.full_report()

    def to_dict(self):
        """The `f111sim trim --json` object as a plain dict."""
        return dict(self._values)


class LinearModel:
    """The linear model about a trim (f111sim.linearize; docs/linearize.md):
    x' = A x + B u, y = C x + D u.

    A, B, C, D are read-only float64 NumPy arrays (rows x columns as in
    `f111sim linearize --json`); state_names, input_names, output_names and
    state_units, input_units, output_units label their rows and columns;
    states_set is the state set; modes the classical modes (one dict each:
    name, found, real, imag, wn_radps, zeta, period_s,
    time_to_half_or_double_s); flying_qualities the MIL-F-8785C assessment
    (specification, class, category, n_alpha_g_per_rad, cap_per_g_s2,
    checks); trim the TrimResult it was linearised about.
    """

    def __init__(self, native):
        self.A = native["A"]
        self.B = native["B"]
        self.C = native["C"]
        self.D = native["D"]
        self.states_set = native["states_set"]
        self.state_names = [s["name"] for s in native["states"]]
        self.state_units = [s["unit"] for s in native["states"]]
        self.input_names = [s["name"] for s in native["inputs"]]
        self.input_units = [s["unit"] for s in native["inputs"]]
        self.output_names = [s["name"] for s in native["outputs"]]
        self.output_units = [s["unit"] for s in native["outputs"]]
        self.modes = native["modes"]
        self.flying_qualities = native["flying_qualities"]
        self.trim = TrimResult(native["trim"])

    def mode(self, name):
        """The mode named `name` (short_period, phugoid, dutch_roll, roll,
        spiral); a KeyError naming the known ones otherwise."""
        for mode in self.modes:
            if mode["name"] == name:
                return mode
        raise KeyError(f"unknown mode {name!r} (known: "
                       f"{', '.join(m['name'] for m in self.modes)})")

    def __repr__(self):
        return (f"LinearModel({self.states_set}: {len(self.state_names)} states, "
                f"{len(self.input_names)} inputs, {len(self.output_names)} outputs)")


def _dataframe(columns, order):
    try:
        import pandas
    except ImportError as error:
        raise ImportError("to_pandas() needs pandas (Debian: python3-pandas)") from error
    return pandas.DataFrame({name: columns[name] for name in order})


class RunResult:
    """A flown scenario: summary (the summary.json content), columns (one
    read-only NumPy array per all.csv column), to_pandas()."""

    def __init__(self, summary, columns, column_order, out):
        self.summary = summary
        self.columns = Fields(columns, "column")
        self._order = column_order
        self.out = out

    @property
    def status(self):
        """"ok", "failed" or "interrupted" (summary.json's status)."""
        return self.summary["status"]

    @property
    def ok(self):
        """True when the flight completed (status "ok")."""
        return self.summary["status"] == "ok"

    @property
    def failure(self):
        """summary.json's failure object (kind, reason, time_s, manoeuvre,
        state), or None."""
        return self.summary["failure"]

    @property
    def end_states(self):
        """The state each manoeuvre ended in, keyed like all.csv."""
        return [m["end_state"] for m in self.summary["manoeuvres"]]

    def to_pandas(self):
        """The columns as a pandas.DataFrame in all.csv's order."""
        return _dataframe(self.columns, self._order)

    def __repr__(self):
        samples = len(self.columns["t_s"]) if "t_s" in self.columns else 0
        return f"RunResult(status={self.status!r}, {samples} samples)"


class BatchResult:
    """A matrix run: index (a NumPy structured array with index.csv's
    columns), columns (the same by name), to_pandas(), wall_time_s per case,
    out (the output folder, None when it was temporary)."""

    def __init__(self, columns, wall_time_s, out):
        import numpy

        self.columns = Fields(columns, "index column")
        self.wall_time_s = numpy.asarray(wall_time_s)
        self.out = out
        self.index = _structured(columns)

    def to_pandas(self):
        """The index as a pandas.DataFrame with index.csv's columns."""
        return _dataframe(self.columns, list(self.columns))

    @property
    def ok(self):
        """True when every case flew to the end (status "ok")."""
        return all(status == "ok" for status in self.columns["status"])

    def __repr__(self):
        return f"BatchResult({len(self.index)} cases, ok={self.ok})"


def _structured(columns):
    import numpy

    fields = []
    for name, values in columns.items():
        if isinstance(values, list):
            width = max([len(v) for v in values] + [1])
            fields.append((name, f"U{width}"))
        else:
            fields.append((name, "f8"))
    count = len(next(iter(columns.values()))) if columns else 0
    index = numpy.empty(count, dtype=fields)
    for name, values in columns.items():
        index[name] = values
    return index
