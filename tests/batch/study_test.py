"""Unit tests of python/f111plot/study.py on made-up batch outputs with known answers."""

import csv
import json
import tempfile
import unittest
from pathlib import Path

from f111plot import study

KN_PER_MPS = 3600.0 / 1852.0  # 1 kn = 1852 m per hour


def write_case(out, case_id, gamma_rate_degps, gamma_cap_deg, speed_per_deg_mps):
    """A flight: level at 300 m/s until tp = 5 s, then gamma = rate (t - tp) up to a cap and
    TAS = 300 - k gamma; sampled at 10 Hz, with one 1 m/s rise before tp (at t >= 2 s)."""
    folder = Path(out) / case_id
    folder.mkdir(parents=True)
    with open(folder / "all.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["t_s", "manoeuvre", "tas_mps", "gamma_deg"])
        for i in range(0, 201):
            t = i / 10.0
            gamma = min(gamma_cap_deg, max(0.0, gamma_rate_degps * (t - 5.0)))
            tas = 300.0 + (1.0 if t >= 2.0 else 0.0) - speed_per_deg_mps * gamma
            writer.writerow([t, 1 if t < 5.0 else 2, tas, gamma])
    summary = {"manoeuvres": [{"index": 1, "start_time_s": 0.0}, {"index": 2, "start_time_s": 5.0}]}
    (folder / "summary.json").write_text(json.dumps(summary))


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

    def test_losses_at_climb_angles_interpolate_between_samples(self):
        # gamma rises 7 deg/s: 15 deg falls between samples (t = 7.142 s); k = 0.5 m/s per deg.
        write_case(self.out, "001-A-1", 7.0, 60.0, 0.5)
        row = study.case_losses(self.out / "001-A-1")
        for angle in (15, 30, 45):
            expected_kn = 0.5 * angle * KN_PER_MPS
            self.assertAlmostEqual(row[f"loss_{angle}_kn"], expected_kn, places=6)
            # The trim speed is 1 m/s below the speed at tp.
            self.assertAlmostEqual(row[f"loss_from_trim_{angle}_kn"],
                                   expected_kn - 1.0 * KN_PER_MPS, places=6)
        self.assertAlmostEqual(row["v_tp_kn"] - row["v_trim_kn"], KN_PER_MPS, places=6)
        self.assertAlmostEqual(row["gamma_max_deg"], 60.0)

    def test_an_angle_never_reached_has_no_loss(self):
        write_case(self.out, "001-A-1", 7.0, 40.0, 0.5)
        row = study.case_losses(self.out / "001-A-1")
        self.assertIsNotNone(row["loss_30_kn"])
        self.assertIsNone(row["loss_45_kn"])

    def test_table_and_figures_are_written_and_failed_cases_listed(self):
        write_case(self.out, "001-A-1", 7.0, 40.0, 0.5)
        write_case(self.out, "002-B-4", 6.0, 60.0, 0.4)
        self.write_index([["001-A-1", "A", "1", "ok", ""], ["002-B-4", "B", "4", "ok", ""],
                          ["003-C-7", "C", "7", "failed", "trim failed"]])
        rows = study.study(self.out, formats=("png",))
        self.assertEqual([r["case"] for r in rows], ["1", "4", "7"])
        table = (self.out / "velocity_bleed_off_table.md").read_text()
        self.assertIn("not reached", table)
        self.assertIn("failed: trim failed", table)
        with open(self.out / "velocity_bleed_off_table.csv", newline="") as f:
            csv_rows = list(csv.DictReader(f))
        self.assertAlmostEqual(float(csv_rows[1]["loss_30_kn"]), 0.4 * 30 * KN_PER_MPS, places=2)
        for number in (30, 31, 32):
            self.assertGreater((self.out / f"figure{number}.png").stat().st_size, 5000)

    def test_missing_index_is_a_study_error(self):
        with self.assertRaises(study.StudyError):
            study.table_rows(self.out)


if __name__ == "__main__":
    unittest.main()
