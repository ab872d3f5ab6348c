"""Reading a run folder written by `f111sim run`: all.csv and summary.json.

all.csv has one row per output sample with the columns of src/io/sample.cc
all_columns(); a reference the current manoeuvre does not use is written as
`nan`. summary.json holds the status, the failure (if any) and each completed
manoeuvre's type, start_time_s and end_time_s.
"""

import csv
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import PlotInputError

SAMPLES_FILE = "all.csv"
SUMMARY_FILE = "summary.json"
# summary.json's status while `f111sim run` (or a batch case) is at work;
# it stays so after a SIGKILL until a rerun (docs/robustness.md).
RUNNING_STATUS = "running"
NOT_COMMITTED = ("status running: the run folder is not committed (its run is still writing "
                 "it, or was killed before its end; rerun it)")

# Columns every figure needs: time, the manoeuvre index and every response
# and control a panel may show. The references are optional (absent = unused).
REQUIRED_COLUMNS = (
    "t_s", "manoeuvre", "tas_mps", "alpha_deg", "gamma_deg", "phi_deg", "heading_deg", "an_g",
    "xe_m", "ye_m", "h_ft", "throttle", "throttle_lagged", "stick_lon", "stick_lat",
)
REFERENCE_COLUMNS = (
    "tas_ref_mps", "alpha_ref_deg", "h_ref_ft", "gamma_ref_deg", "phi_ref_deg", "an_ref_g",
    "heading_ref_deg", "xe_ref_m", "ye_ref_m",
)


@dataclass(frozen=True)
class ManoeuvreSpan:
    index: int  # 1-based, as in the scenario
    type: str
    start_time_s: float
    end_time_s: float
    failed: bool = False


@dataclass(frozen=True)
class Failure:
    reason: str
    time_s: float
    manoeuvre: int


@dataclass
class RunData:
    name: str
    columns: dict  # column name -> numpy array, one value a sample
    spans: list = field(default_factory=list)  # ManoeuvreSpan, in time order
    failure: Failure = None
    title: str = ""

    def has_reference(self, column):
        """True when the reference column exists and some sample uses it (is not nan)."""
        values = self.columns.get(column)
        return values is not None and bool(np.any(np.isfinite(values)))


def read_samples(csv_path):
    """Reads all.csv into {column: array}; raises PlotInputError naming the file and problem."""
    path = Path(csv_path)
    if not path.is_file():
        raise PlotInputError(path, "file not found (expected the all.csv that `f111sim run` "
                             "writes into its --out folder)")
    with path.open(newline="") as stream:
        rows = list(csv.reader(stream))
    if not rows or not any(cell.strip() for cell in rows[0]):
        raise PlotInputError(path, "empty file: no header line with the column names")
    header = [name.strip() for name in rows[0]]
    missing = [name for name in REQUIRED_COLUMNS if name not in header]
    if missing:
        raise PlotInputError(path, "missing required column(s) " + ", ".join(missing)
                             + f" (the header has {len(header)} column(s); all.csv of "
                             "`f111sim run` has them all)")
    body = [row for row in rows[1:] if row]
    if not body:
        raise PlotInputError(path, "no samples: the header is there but no data rows follow "
                             "(did the trim fail? see summary.json)")
    return columns_from_rows(path, header, body)


def columns_from_rows(path, header, body):
    """{column: array} of a CSV's data rows (lists of texts under `header`); PlotInputError
    naming `path`, the line and the column for a row of the wrong length or a non-number."""
    values = np.empty((len(body), len(header)))
    for row_number, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise PlotInputError(path, f"line {row_number} has {len(row)} value(s), "
                                 f"the header {len(header)}")
        for column_number, text in enumerate(row):
            try:
                values[row_number - 2, column_number] = float(text)
            except ValueError:
                raise PlotInputError(path, f"line {row_number}, column "
                                     f"'{header[column_number]}': '{text}' is not a number "
                                     "(numbers or nan allowed)") from None
    return {name: values[:, i] for i, name in enumerate(header)}


def read_summary(json_path):
    """Reads summary.json; None (with a warning) when the file is absent."""
    path = Path(json_path)
    if not path.is_file():
        print(f"f111sim-plot: warning: {path} not found: no manoeuvre boundaries or status "
              "shown", file=sys.stderr)
        return None
    try:
        summary = json.loads(path.read_text())
    except json.JSONDecodeError as error:
        raise PlotInputError(path, f"not valid JSON ({error})") from None
    if not isinstance(summary, dict):
        raise PlotInputError(path, "expected a JSON object with status, failure and manoeuvres")
    if summary.get("status") == RUNNING_STATUS:
        raise PlotInputError(path, NOT_COMMITTED)
    return summary


def failure_from_summary(summary):
    """The failure of a run whose summary status is 'failed', else None."""
    if not summary or summary.get("status") != "failed":
        return None
    failure = summary.get("failure") or {}
    return Failure(reason=str(failure.get("reason", "unknown reason")),
                   time_s=float(failure.get("time_s", math.inf)),
                   manoeuvre=int(failure.get("manoeuvre", 0)))


def manoeuvre_spans(summary, times_s, manoeuvre_index):
    """The manoeuvres flown, from summary.json; the failing one ends at the failure.

    Without a summary (or with an empty manoeuvre list) the spans come from the
    all.csv manoeuvre column, typed from the scenario echo when there is one.
    """
    records = (summary or {}).get("manoeuvres") or []
    spans = [ManoeuvreSpan(int(m["index"]), str(m["type"]), float(m["start_time_s"]),
                           float(m["end_time_s"])) for m in records]
    failure = failure_from_summary(summary)
    scenario_types = _scenario_types(summary)
    if failure and failure.manoeuvre > 0 and all(s.index != failure.manoeuvre for s in spans):
        start = spans[-1].end_time_s if spans else _first_time(times_s, manoeuvre_index,
                                                                failure.manoeuvre)
        spans.append(ManoeuvreSpan(failure.manoeuvre,
                                   scenario_types.get(failure.manoeuvre, "manoeuvre"), start,
                                   failure.time_s, failed=True))
    if not spans:
        spans = _spans_from_samples(times_s, manoeuvre_index, scenario_types)
    return sorted(spans, key=lambda s: s.start_time_s)


def _scenario_types(summary):
    manoeuvres = ((summary or {}).get("scenario") or {}).get("manoeuvres") or []
    return {i: str(m.get("type", "manoeuvre")) for i, m in enumerate(manoeuvres, start=1)
            if isinstance(m, dict)}


def _first_time(times_s, manoeuvre_index, index):
    matches = np.flatnonzero(manoeuvre_index == index)
    return float(times_s[matches[0]]) if matches.size else float(times_s[0])


def _spans_from_samples(times_s, manoeuvre_index, scenario_types):
    spans = []
    change = np.flatnonzero(np.diff(manoeuvre_index) != 0) + 1
    starts = np.concatenate(([0], change))
    ends = np.concatenate((change, [len(times_s) - 1]))
    for first, last in zip(starts, ends):
        index = int(manoeuvre_index[first])
        if index > 0:
            spans.append(ManoeuvreSpan(index, scenario_types.get(index, "manoeuvre"),
                                       float(times_s[first]), float(times_s[last])))
    return spans


def truncate_at(columns, time_s):
    """The samples up to and including time_s (a failed run is plotted up to its failure)."""
    keep = columns["t_s"] <= time_s + 1e-9
    return {name: values[keep] for name, values in columns.items()}


def load_run(run_dir):
    """Reads a run folder; raises PlotInputError for a missing folder or unusable files."""
    folder = Path(run_dir)
    if not folder.is_dir():
        raise PlotInputError(folder, "run folder not found (give the --out folder of "
                             "`f111sim run`, holding all.csv and summary.json)")
    summary = read_summary(folder / SUMMARY_FILE)  # first: a running folder's CSVs are partial
    columns = read_samples(folder / SAMPLES_FILE)
    failure = failure_from_summary(summary)
    if failure and math.isfinite(failure.time_s):
        columns = truncate_at(columns, failure.time_s)
        if columns["t_s"].size == 0:
            raise PlotInputError(folder / SAMPLES_FILE, "no samples before the failure at "
                                 f"{failure.time_s:g} s")
    spans = manoeuvre_spans(summary, columns["t_s"], columns["manoeuvre"])
    scenario = (summary or {}).get("scenario") or {}
    title = str(scenario.get("title") or folder.resolve().name)
    return RunData(name=folder.resolve().name, columns=columns, spans=spans, failure=failure,
                   title=title)
