"""Unit tests of the f111plot package (run with /usr/bin/python3 -m unittest)."""

import contextlib
import io
import math
import struct
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))

import plot_fixtures as fx  # noqa: E402
from f111plot import cli  # noqa: E402
from f111plot.errors import PlotInputError  # noqa: E402
from f111plot.figure import figure_title, manoeuvre_labels, run_figure_size_in  # noqa: E402
from f111plot.panels import choose_panels, heading_change_deg, turns, unwrap_deg  # noqa: E402
from f111plot.rundata import ManoeuvreSpan, load_run, manoeuvre_spans, read_samples  # noqa: E402
from f111plot.run import parse_formats, plot_run  # noqa: E402


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = Path(self._tmp.name)

    def tearDown(self):
        self._tmp.cleanup()

    def run_folder(self, name, columns, summary=None, names=fx.ALL_COLUMNS):
        return fx.write_run(self.tmp / name, columns, summary, names)


class HeadingTest(unittest.TestCase):
    def test_unwrap_removes_the_jump_through_north(self):
        np.testing.assert_allclose(unwrap_deg([350.0, 355.0, 0.0, 5.0]), [350, 355, 360, 365])

    def test_unwrap_keeps_nan_where_a_reference_is_unused(self):
        result = unwrap_deg([math.nan, 358.0, 2.0, math.nan, 6.0])
        self.assertTrue(math.isnan(result[0]) and math.isnan(result[3]))
        np.testing.assert_allclose(result[[1, 2, 4]], [358.0, 362.0, 366.0])

    def test_a_twenty_degree_turn_through_north_is_twenty_degrees(self):
        columns = fx.level_flight()
        columns["heading_deg"] = np.linspace(350.0, 370.0, columns["t_s"].size) % 360.0
        self.assertAlmostEqual(heading_change_deg(columns), 20.0, places=9)
        self.assertTrue(turns(columns))

    def test_a_full_circle_counts_360_degrees(self):
        # Heading rate of a coordinated turn: g tan(phi) / V = 9.807 * tan 60 / 200 rad/s.
        rate_degps = math.degrees(9.807 * math.tan(math.radians(60.0)) / 200.0)
        columns = fx.level_turn(bank_deg=60.0, turn_start_s=5.0, turn_end_s=85.0,
                                duration_s=90.0)
        self.assertAlmostEqual(heading_change_deg(columns), rate_degps * 80.0, places=6)
        self.assertGreater(heading_change_deg(columns), 360.0)


class PanelSelectionTest(TempDirTest):
    def plan(self, columns, summary=None):
        with contextlib.redirect_stderr(io.StringIO()):  # no summary.json: a warning
            return choose_panels(load_run(self.run_folder("run", columns, summary)))

    def test_a_level_turn_gets_bank_heading_and_ground_track(self):
        plan = self.plan(fx.level_turn(), fx.summary_of([("level_turn", 0.0, 20.0)]))
        keys = plan.keys()
        for key in ("stick_lon", "stick_lat", "throttle", "bank", "heading", "ground_track"):
            self.assertIn(key, keys)
        self.assertIn("bank", [p.key for p in plan.right])  # phi_ref is used: on the right
        self.assertIn("heading", [p.key for p in plan.left])  # no heading reference
        self.assertEqual(plan.right[-1].key, "ground_track")

    def test_a_pullup_gets_no_ground_track_bank_or_heading(self):
        plan = self.plan(fx.pullup(), fx.summary_of([("pullup", 0.0, 20.0)]))
        keys = plan.keys()
        for key in ("ground_track", "bank", "heading", "stick_lat"):
            self.assertNotIn(key, keys)
        self.assertEqual([p.key for p in plan.right], ["an"])  # the one reference used
        self.assertIn("altitude", [p.key for p in plan.left])
        self.assertIn("alpha", [p.key for p in plan.left])
        self.assertNotIn("an", [p.key for p in plan.left])  # shown once, over its reference

    def test_constant_responses_are_left_out(self):
        plan = self.plan(fx.level_flight())
        self.assertEqual(plan.keys(), ["stick_lon", "throttle"])
        self.assertEqual(plan.right, ())

    def test_a_reference_partly_nan_is_plotted_and_an_all_nan_one_is_not(self):
        columns = fx.pullup()
        columns["an_ref_g"][: columns["t_s"].size // 2] = math.nan
        plan = self.plan(columns)
        self.assertEqual([p.key for p in plan.right], ["an"])
        columns["an_ref_g"][:] = math.nan
        self.assertEqual(self.plan(columns).right, ())

    def test_a_reference_column_absent_from_the_file_counts_as_unused(self):
        names = [n for n in fx.ALL_COLUMNS if n != "an_ref_g"]
        with contextlib.redirect_stderr(io.StringIO()):
            run = load_run(self.run_folder("run", fx.pullup(), names=names))
        self.assertEqual(choose_panels(run).right, ())

    def test_ground_track_overlays_the_cartesian_reference_when_present(self):
        columns = fx.level_turn()
        columns["xe_ref_m"] = columns["xe_m"] + 10.0
        columns["ye_ref_m"] = columns["ye_m"]
        track = self.plan(columns).right[-1]
        self.assertEqual([s.column for s in track.series], ["ye_m", "ye_ref_m"])


class SamplesTest(TempDirTest):
    def test_nan_is_read_as_nan_and_numbers_exactly(self):
        columns = fx.pullup()
        folder = self.run_folder("run", columns)
        read = read_samples(folder / "all.csv")
        self.assertTrue(np.all(np.isnan(read["phi_ref_deg"])))
        np.testing.assert_array_equal(read["an_ref_g"], columns["an_ref_g"])
        np.testing.assert_array_equal(read["h_ft"], columns["h_ft"])


class BoundaryTest(TempDirTest):
    def test_spans_come_from_summary_in_time_order(self):
        summary = fx.summary_of([("level_turn", 0.0, 29.98), ("altitude_change_turn", 29.98,
                                                               79.97)])
        run = load_run(self.run_folder("run", fx.level_turn(duration_s=80.0), summary))
        self.assertEqual([(s.index, s.type, s.start_time_s, s.end_time_s) for s in run.spans],
                         [(1, "level_turn", 0.0, 29.98), (2, "altitude_change_turn", 29.98,
                                                          79.97)])
        self.assertIsNone(run.failure)
        self.assertEqual(run.title, "synthetic flight")

    def test_a_failed_run_is_cut_at_the_failure_and_its_manoeuvre_marked(self):
        columns = fx.pullup(duration_s=20.0)
        columns["manoeuvre"] = np.where(columns["t_s"] < 10.0, 1.0, 2.0)
        failure = {"reason": "altitude left the atmosphere", "time_s": 12.5, "manoeuvre": 2}
        summary = fx.summary_of([("pullup", 0.0, 10.0)], failure=failure,
                                scenario_types=["pullup", "dive_climb"])
        run = load_run(self.run_folder("run", columns, summary))
        self.assertAlmostEqual(float(run.columns["t_s"][-1]), 12.5)
        self.assertEqual(run.columns["t_s"].size, 126)  # 0.0 .. 12.5 s at 10 samples/s
        last = run.spans[-1]
        self.assertEqual((last.index, last.type, last.start_time_s, last.end_time_s, last.failed),
                         (2, "dive_climb", 10.0, 12.5, True))
        title = figure_title(run)
        self.assertIn("FAILED at 12.50 s", title)
        self.assertIn("altitude left the atmosphere", title)

    def test_without_a_summary_spans_come_from_the_manoeuvre_column(self):
        t = np.arange(0.0, 6.0, 1.0)
        spans = manoeuvre_spans(None, t, np.array([1, 1, 2, 2, 2, 3], dtype=float))
        self.assertEqual([(s.index, s.start_time_s, s.end_time_s) for s in spans],
                         [(1, 0.0, 2.0), (2, 2.0, 5.0), (3, 5.0, 5.0)])

    def test_a_missing_summary_still_plots(self):
        folder = self.run_folder("run", fx.pullup())
        with contextlib.redirect_stderr(io.StringIO()) as err:
            run = load_run(folder)
        self.assertIn("summary.json not found", err.getvalue())
        self.assertEqual([s.index for s in run.spans], [1])


class LabelTest(unittest.TestCase):
    def test_labels_shorten_to_the_index_where_the_next_manoeuvre_starts_too_soon(self):
        spans = [ManoeuvreSpan(1, "level_turn", 0.0, 10.0), ManoeuvreSpan(2, "pullup", 10.0, 12.0),
                 ManoeuvreSpan(3, "dive_climb", 12.0, 60.0),
                 ManoeuvreSpan(4, "hook_turn", 60.0, 80.0)]
        # 80 s over 4 in: 20 s an inch; "1: level turn" is 13 characters of 0.06 in = 15.6 s,
        # more than the 10 s to the next start; "3: dive climb" fits in 48 s; the last always.
        texts = [text for _, text, _ in manoeuvre_labels(spans, 0.0, 80.0, 4.0)]
        self.assertEqual(texts, ["1", "2", "3: dive climb", "4: hook turn"])


class InputErrorTest(TempDirTest):
    def assert_error(self, folder, *fragments):
        with self.assertRaises(PlotInputError) as caught:
            load_run(folder)
        for fragment in fragments:
            self.assertIn(fragment, str(caught.exception))

    def test_missing_folder(self):
        self.assert_error(self.tmp / "nowhere", str(self.tmp / "nowhere"), "run folder not found")

    def test_missing_all_csv(self):
        (self.tmp / "run").mkdir()
        self.assert_error(self.tmp / "run", str(self.tmp / "run" / "all.csv"), "file not found")

    def test_missing_columns_are_named(self):
        names = [n for n in fx.ALL_COLUMNS if n not in ("stick_lat", "h_ft")]
        folder = self.run_folder("run", fx.level_flight(), names=names)
        self.assert_error(folder, "all.csv", "missing required column(s) h_ft, stick_lat")

    def test_empty_file(self):
        (self.tmp / "run").mkdir()
        (self.tmp / "run" / "all.csv").write_text("")
        self.assert_error(self.tmp / "run", "all.csv", "empty file")

    def test_header_without_samples(self):
        (self.tmp / "run").mkdir()
        (self.tmp / "run" / "all.csv").write_text(",".join(fx.ALL_COLUMNS) + "\n")
        self.assert_error(self.tmp / "run", "all.csv", "no samples")

    def test_a_value_that_is_not_a_number(self):
        folder = self.run_folder("run", fx.level_flight())
        lines = (folder / "all.csv").read_text().splitlines()
        lines[3] = lines[3].replace("200.0", "fast", 1)
        (folder / "all.csv").write_text("\n".join(lines) + "\n")
        self.assert_error(folder, "line 4, column 'tas_mps': 'fast' is not a number")

    def test_a_summary_that_is_not_json(self):
        folder = self.run_folder("run", fx.level_flight())
        (folder / "summary.json").write_text("{status: ok")
        self.assert_error(folder, "summary.json", "not valid JSON")

    def test_unknown_format(self):
        with self.assertRaises(PlotInputError) as caught:
            parse_formats("png,gif")
        self.assertIn("'png,gif' is not allowed", str(caught.exception))
        self.assertEqual(parse_formats("svg, PNG"), ("svg", "png"))

    def test_the_command_exits_2_naming_the_file(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            status = cli.main([str(self.tmp / "nowhere")])
        self.assertEqual(status, 2)
        self.assertIn(str(self.tmp / "nowhere"), err.getvalue())


class RenderTest(TempDirTest):
    def test_a_turn_renders_one_svg_axes_a_panel_and_the_png_at_the_requested_size(self):
        summary = fx.summary_of([("level_turn", 0.0, 10.0), ("level_turn", 10.0, 20.0)])
        folder = self.run_folder("turn", fx.level_turn(), summary)
        written = plot_run(folder, self.tmp / "out", ("png", "svg"), dpi=50)
        self.assertEqual([p.name for p in written], ["turn.png", "turn.svg"])
        run = load_run(folder)
        plan = choose_panels(run)
        png = written[0].read_bytes()
        self.assertEqual(png[:8], b"\x89PNG\r\n\x1a\n")
        width_in, height_in = run_figure_size_in(run, plan)
        self.assertEqual(struct.unpack(">II", png[16:24]),
                         (math.floor(width_in * 50 + 1e-9), math.floor(height_in * 50 + 1e-9)))
        self.assertEqual(width_in, 11.0)
        root = ElementTree.parse(written[1]).getroot()
        axes = [g for g in root.iter("{http://www.w3.org/2000/svg}g")
                if g.get("id", "").startswith("axes_")]
        self.assertEqual(len(axes), plan.panel_count())
        texts = [element.text or "" for element in root.iter("{http://www.w3.org/2000/svg}text")]
        for label in ("1: level turn", "2: level turn", "Reference trajectories",
                      "Aircraft control inputs and response", "Eastward coordinate Ye (m)"):
            self.assertIn(label, texts)

    def test_the_same_run_gives_the_same_bytes(self):
        folder = self.run_folder("turn", fx.level_turn(), fx.summary_of([("level_turn", 0.0,
                                                                          20.0)]))
        first = plot_run(folder, self.tmp / "a", ("png", "svg"), dpi=40)
        second = plot_run(folder, self.tmp / "b", ("png", "svg"), dpi=40)
        for a, b in zip(first, second):
            self.assertEqual(a.read_bytes(), b.read_bytes(), a.name)


if __name__ == "__main__":
    unittest.main()
