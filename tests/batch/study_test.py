"""Unit tests of python/f111plot/study.py (Figures 30-32) on made-up batch outputs."""

import csv
import tempfile
import unittest
from pathlib import Path

from f111plot import study

KN_PER_MPS = 3600.0 / 1852.0  # 1 kn = 1852 m per hour


def write_case(out, case_id, gamma_rate_degps, gamma_cap_deg, speed_per_deg_mps):
    """A flight: level at 300 m/s until 5 s, then gamma = rate (t - 5) up to a cap held to 15 s,
    then falling; TAS = 300 - k gamma; sampled at 10 Hz."""
    folder = Path(out) / case_id
    folder.mkdir(parents=True)
    with open(folder / "all.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["t_s", "manoeuvre", "tas_mps", "gamma_deg"])
        for i in range(0, 201):
            t = i / 10.0
            gamma = min(gamma_cap_deg, max(0.0, gamma_rate_degps * (t - 5.0)))
            if t > 15.0:
                gamma -= 2.0 * (t - 15.0)
            writer.writerow([t, 1 if t < 5.0 else 2, 300.0 - speed_per_deg_mps * gamma, gamma])


class StudyTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def write_index(self, rows):
        with open(self.out / "index.csv", "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["case_id", "profile", "case", "status", "reason"])
            writer.writerows(rows)

    def test_history_is_cut_at_the_first_climb_angle_maximum(self):
        write_case(self.out, "001-A-1", 7.0, 40.0, 0.5)
        _, tas, gamma = study.read_history(self.out / "001-A-1")
        v_kn, g = study.until_first_peak(tas, gamma)
        # gamma reaches its 40 deg cap at t = 5 + 40/7 s: sample 108 (t = 10.8 s) is the first.
        self.assertEqual(len(g), 109)
        self.assertAlmostEqual(g[-1], 40.0)
        self.assertAlmostEqual(v_kn[-1], (300.0 - 0.5 * 40.0) * KN_PER_MPS, places=9)
        self.assertAlmostEqual(v_kn[0], 300.0 * KN_PER_MPS, places=9)

    def test_figures_are_written_and_failed_cases_skipped(self):
        write_case(self.out, "001-A-1", 7.0, 40.0, 0.5)
        write_case(self.out, "002-B-4", 6.0, 60.0, 0.4)
        self.write_index([["001-A-1", "A", "1", "ok", ""], ["002-B-4", "B", "4", "ok", ""],
                          ["003-C-7", "C", "7", "failed", "trim failed"]])
        written = study.study(self.out, formats=("png",))
        self.assertEqual(sorted(p.name for p in written),
                         ["figure30.png", "figure31.png", "figure32.png"])
        for number in (30, 31, 32):
            self.assertGreater((self.out / f"figure{number}.png").stat().st_size, 5000)

    def test_missing_index_is_a_study_error(self):
        with self.assertRaises(study.StudyError):
            study.study(self.out)

    def test_an_index_of_another_matrix_is_a_study_error(self):
        with open(self.out / "index.csv", "w") as f:
            f.write("case_id,mach,status,reason\n001-0.7,0.7,ok,\n")
        with self.assertRaises(study.StudyError):
            study.read_index(self.out)


if __name__ == "__main__":
    unittest.main()
