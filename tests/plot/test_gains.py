"""Unit tests of f111plot.gains, the figures of `f111sim tune`'s gains against condition (run
with /usr/bin/python3 -m unittest, or pytest)."""

import contextlib
import io
import math
import sys
import tempfile
import unittest
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))

from f111plot import gains  # noqa: E402
from f111plot.errors import PlotInputError  # noqa: E402

# The header of the gains.csv that `f111sim tune --sweeps-deg 26 55 --machs 0.6 0.8
# --altitudes-ft 400 20000 --evaluations 4` wrote (apps/f111sim/tune_command.cc gains_csv).
HEADER = (
    "sweep_deg,mach,altitude_ft,mass_kg,trimmed,alpha_proportional_per_deg,"
    "alpha_integral_per_deg_s,alpha_alpha_rate_per_degps,altitude_proportional_per_m,"
    "altitude_derivative_per_mps,altitude_climb_angle_per_deg,climb_angle_proportional_per_deg,"
    "climb_angle_integral_per_deg_s,climb_angle_climb_rate_per_degps,bank_proportional_per_deg,"
    "bank_integral_per_deg_s,bank_derivative_per_degps,velocity_proportional_per_mps,"
    "velocity_integral_per_m,velocity_derivative_per_mps2,table6_alpha_proportional_per_deg,"
    "table6_alpha_integral_per_deg_s,table6_alpha_alpha_rate_per_degps,"
    "table6_altitude_proportional_per_m,table6_altitude_derivative_per_mps,"
    "table6_altitude_climb_angle_per_deg,table6_climb_angle_proportional_per_deg,"
    "table6_climb_angle_integral_per_deg_s,table6_climb_angle_climb_rate_per_degps,"
    "table6_bank_proportional_per_deg,table6_bank_integral_per_deg_s,"
    "table6_bank_derivative_per_degps,table6_velocity_proportional_per_mps,"
    "table6_velocity_integral_per_m,table6_velocity_derivative_per_mps2").split(",")
GAIN_COUNT = 15
SWEEPS = (26.0, 55.0)
MACHS = (0.6, 0.8, 0.95)
ALTITUDES = (400.0, 20000.0)
UNTRIMMED = (55.0, 0.6, 20000.0)  # as a slow condition high up fails to trim
MASS_KG = 30000.0
FIGURES = ("gains_bank", "gains_velocity", "gains_altitude", "gains_alpha", "gains_climb_angle")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MAX_PNG_BYTES = 150_000
PNG_COLOUR_TYPE_BYTE = 25  # in the IHDR chunk, after the signature, length, type and size
PNG_PALETTE = 3  # save_figure's png_colours: an indexed-colour PNG


def tuned_gain(sweep, mach, altitude, k):
    """A smooth, distinct value per gain and condition (the tuned columns)."""
    return -0.01 * (k + 1) * (1.0 + sweep / 100.0 + mach + altitude / 1.0e5)


def table6_gain(sweep, mach, altitude, k):
    return 0.8 * tuned_gain(sweep, mach, altitude, k)


def write_gains(folder, header=HEADER, untrimmed=(UNTRIMMED,)):
    """A gains.csv over SWEEPS x MACHS x ALTITUDES, written as tune writes it: an untrimmed
    condition has 0 for its gains and nan for Table 6's."""
    folder.mkdir(parents=True, exist_ok=True)
    lines = [",".join(header)]
    for sweep in SWEEPS:
        for mach in MACHS:
            for altitude in ALTITUDES:
                trimmed = (sweep, mach, altitude) not in untrimmed
                values = {"sweep_deg": sweep, "mach": mach, "altitude_ft": altitude,
                          "mass_kg": MASS_KG, "trimmed": int(trimmed)}
                first = HEADER.index("trimmed") + 1
                for k, name in enumerate(HEADER[first:first + GAIN_COUNT]):
                    values[name] = tuned_gain(sweep, mach, altitude, k) if trimmed else 0.0
                    values["table6_" + name] = (table6_gain(sweep, mach, altitude, k)
                                                if trimmed else math.nan)
                lines.append(",".join(f"{values[name]:.9g}" for name in header))
    (folder / "gains.csv").write_text("\n".join(lines) + "\n")
    return folder


class GainsTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = Path(self._tmp.name)

    def tearDown(self):
        self._tmp.cleanup()

    def test_the_fixture_header_has_every_column_the_plotter_needs(self):
        self.assertEqual(sorted(set(gains.required_columns()) - set(HEADER)), [])

    def test_one_png_per_loop(self):
        folder = write_gains(self.tmp / "tune")
        written = gains.plot_gains(folder)
        self.assertEqual([p.name for p in written], [f"{name}.png" for name in FIGURES])
        for path in written:
            data = path.read_bytes()
            self.assertEqual(data[:8], PNG_SIGNATURE)
            self.assertEqual(data[PNG_COLOUR_TYPE_BYTE], PNG_PALETTE, path.name)
            self.assertLess(len(data), MAX_PNG_BYTES, path.name)

    def test_the_same_data_give_the_same_bytes(self):
        folder = write_gains(self.tmp / "tune")
        first = gains.plot_gains(folder, self.tmp / "a", ("png", "svg"))
        second = gains.plot_gains(folder, self.tmp / "b", ("png", "svg"))
        self.assertEqual(len(first), len(FIGURES) * 2)
        for a, b in zip(first, second):
            self.assertEqual(a.name, b.name)
            self.assertEqual(a.read_bytes(), b.read_bytes(), a.name)

    def test_a_panel_per_gain_and_altitude_with_a_line_per_sweep_tuned_and_table6(self):
        data = gains.read_gains(write_gains(self.tmp / "tune"))
        _, title, loop_gains = gains.LOOPS[0]
        figure = gains.render(data, title, loop_gains)
        self.assertEqual(len(figure.axes), len(loop_gains) * len(ALTITUDES))
        top_left = figure.axes[0]
        self.assertEqual(top_left.get_title(), "h 400 ft")
        self.assertEqual(top_left.get_ylabel(), "Kφp (stick/deg)")
        styles = [line.get_linestyle() for line in top_left.get_lines()]
        self.assertEqual(styles, ["-", "--"] * len(SWEEPS))
        tuned = top_left.get_lines()[0]
        self.assertEqual(list(tuned.get_xdata()), list(MACHS))
        k = HEADER.index("bank_proportional_per_deg") - HEADER.index("trimmed") - 1
        self.assertAlmostEqual(tuned.get_ydata()[1], tuned_gain(SWEEPS[0], MACHS[1], 400.0, k))
        labels = [text.get_text() for text in figure.legends[0].get_texts()]
        self.assertEqual(labels, ["Λ 26°", "Λ 55°", "tuned", "Table 6", "did not trim"])

    def test_an_untrimmed_condition_breaks_the_line_and_is_marked_and_captioned(self):
        data = gains.read_gains(write_gains(self.tmp / "tune"))
        sweep, mach, altitude = UNTRIMMED
        machs, values = gains.line(data, "bank_proportional_per_deg", sweep, MASS_KG, altitude)
        self.assertEqual(machs, list(MACHS))
        self.assertTrue(math.isnan(values[MACHS.index(mach)]))
        self.assertEqual(gains.untrimmed(data, MASS_KG, altitude), [(mach, sweep)])
        self.assertIn("1 of 12 conditions did not trim", gains.caption(data))

    def test_all_trimmed_no_untrimmed_legend_entry_or_caption(self):
        data = gains.read_gains(write_gains(self.tmp / "tune", untrimmed=()))
        _, title, loop_gains = gains.LOOPS[1]
        figure = gains.render(data, title, loop_gains)
        labels = [text.get_text() for text in figure.legends[0].get_texts()]
        self.assertNotIn("did not trim", labels)
        self.assertNotIn("did not trim", gains.caption(data))

    def test_two_masses_get_a_column_each_per_altitude(self):
        folder = write_gains(self.tmp / "tune")
        text = (folder / "gains.csv").read_text().splitlines()
        heavier = [line.replace(f",{MASS_KG:g},", ",35000,", 1) for line in text[1:]]
        (folder / "gains.csv").write_text("\n".join(text + heavier) + "\n")
        columns, headings = gains.panel_columns(gains.read_gains(folder))
        self.assertEqual(len(columns), 2 * len(ALTITUDES))
        self.assertEqual(headings[0], "h 400 ft, m 30000 kg")


class GainsInputErrorTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = Path(self._tmp.name)

    def tearDown(self):
        self._tmp.cleanup()

    def assert_error(self, folder, *fragments):
        with self.assertRaises(PlotInputError) as caught:
            gains.plot_gains(folder)
        for fragment in fragments:
            self.assertIn(fragment, str(caught.exception))

    def run_command(self, argv):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            status = gains.main(argv)
        return status, err.getvalue()

    def test_missing_folder(self):
        self.assert_error(self.tmp / "nowhere", str(self.tmp / "nowhere"), "folder not found")

    def test_a_folder_without_gains_csv(self):
        (self.tmp / "tune").mkdir()
        self.assert_error(self.tmp / "tune", str(self.tmp / "tune" / "gains.csv"),
                          "file not found")
        status, err = self.run_command([str(self.tmp / "tune")])
        self.assertEqual(status, 2)
        self.assertIn(str(self.tmp / "tune" / "gains.csv"), err)

    def test_missing_columns_are_named(self):
        header = [c for c in HEADER if c not in ("mach", "table6_bank_integral_per_deg_s")]
        folder = write_gains(self.tmp / "tune", header=header)
        self.assert_error(folder, "gains.csv",
                          "missing column(s) mach, table6_bank_integral_per_deg_s")
        status, err = self.run_command([str(folder)])
        self.assertEqual(status, 2)
        self.assertIn(str(folder / "gains.csv"), err)
        self.assertIn("table6_bank_integral_per_deg_s", err)

    def test_empty_file_and_header_without_rows(self):
        (self.tmp / "tune").mkdir()
        (self.tmp / "tune" / "gains.csv").write_text("")
        self.assert_error(self.tmp / "tune", "gains.csv", "empty file")
        (self.tmp / "tune" / "gains.csv").write_text(",".join(HEADER) + "\n")
        self.assert_error(self.tmp / "tune", "gains.csv", "no conditions")

    def test_a_value_that_is_not_a_number(self):
        folder = write_gains(self.tmp / "tune")
        lines = (folder / "gains.csv").read_text().splitlines()
        lines[2] = "fast" + lines[2][lines[2].index(","):]
        (folder / "gains.csv").write_text("\n".join(lines) + "\n")
        self.assert_error(folder, "line 3, column 'sweep_deg': 'fast' is not a number")

    def test_unknown_format(self):
        folder = write_gains(self.tmp / "tune")
        status, err = self.run_command([str(folder), "--format", "gif"])
        self.assertEqual(status, 2)
        self.assertIn("'gif' is not allowed", err)


if __name__ == "__main__":
    unittest.main()
