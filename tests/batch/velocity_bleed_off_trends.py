"""The trends §7 of DSTO-RR-0129 states, asserted on the airspeed-loss table that
`f111sim batch data/studies/velocity_bleed_off.json --out OUT` writes (OUT/airspeed_loss.csv,
rows = case, columns "loss_<angle>_kn:<profile>") and on the approach figures of OUT/index.csv;
OUT from F111_STUDY_OUT."""

import csv
import os
import unittest
from pathlib import Path

ANGLES = ("15", "30", "45")
PROFILES = "ABCD"
# Table 19 pairs differing only in drag (Cdw 0 -> 0.01) and only in mass (60 000 -> 80 000 lb).
MORE_DRAG = (("1", "4"), ("2", "5"), ("3", "6"))
MORE_MASS = (("4", "7"), ("5", "8"), ("6", "9"))
# The cases whose trim lever is below minimum afterburner, so that profiles C and D advance
# it 4 s before tp (in cases 4 and 7 it is above and is held; docs/velocity_bleed_off.md).
ADVANCED_CASES = ("1", "2", "3", "5", "6", "8", "9")
# A speed difference smaller than this (kn) is not a trend.
MIN_DIFFERENCE_KN = 0.2


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load_table():
    """{(case, profile): row}: the index row (status, approach figures) and the table's losses
    (an empty table cell is a combination Table 19 does not list)."""
    out = Path(os.environ["F111_STUDY_OUT"])
    table = {}
    for row in read_csv(out / "index.csv"):
        table[(row["case"], row["profile"])] = dict(row)
    for row in read_csv(out / "airspeed_loss.csv"):
        for p in PROFILES:
            for angle in ANGLES:
                cell = row[f"loss_{angle}_kn:{p}"]
                key = (row["case"], p)
                if cell:
                    table[key][f"table_loss_{angle}_kn"] = cell
                else:
                    assert key not in table, f"{key} flew but has no airspeed_loss cell"
    return table


def loss(row, angle):
    return float(row[f"table_loss_{angle}_kn"])


class VelocityBleedOffTrends(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.table = load_table()

    def test_every_case_flew_and_reached_45_deg(self):
        self.assertEqual(len(self.table), 29)
        for key, row in self.table.items():
            self.assertEqual(row["status"], "ok", key)
            self.assertGreater(float(row["gamma_max_deg"]), 45.0, key)
            for angle in ANGLES:
                # The table's cell is the index's V(tp) - V(gamma).
                self.assertAlmostEqual(loss(row, angle), float(row["v_tp_kn"])
                                       - float(row[f"tas_at_gamma_{angle}_kn"]), delta=1e-6)

    def test_loss_falls_as_thrust_rises(self):
        # A > B > C, D at each climb angle, same case.
        for case in map(str, range(1, 10)):
            for angle in ANGLES:
                losses = {p: loss(self.table[(case, p)], angle) for p in PROFILES
                          if (case, p) in self.table}
                ordered = [p for p in "AB" if p in losses]
                for higher, lower in zip(ordered, ordered[1:]):
                    self.assertGreater(losses[higher], losses[lower] + MIN_DIFFERENCE_KN,
                                       (case, angle, higher, lower))
                last = ordered[-1] if ordered else None
                for p in "CD":
                    if last:
                        self.assertGreater(losses[last], losses[p] + MIN_DIFFERENCE_KN,
                                           (case, angle, last, p))
                # Maximum afterburner from tp (D) beats it from tp + 5 s (C).
                self.assertGreater(losses["C"], losses["D"] + MIN_DIFFERENCE_KN, (case, angle))

    def test_c_and_d_gain_speed_before_the_climb_angle_changes(self):
        for case in ADVANCED_CASES:
            for p in "CD":
                row = self.table[(case, p)]
                self.assertLess(abs(float(row["gamma_tp_deg"])), 0.5, (case, p))
                self.assertGreater(float(row["v_tp_kn"]) - float(row["v_trim_kn"]),
                                   MIN_DIFFERENCE_KN, (case, p))
        for p in "AB":
            for case in ADVANCED_CASES:
                if (case, p) in self.table:
                    row = self.table[(case, p)]
                    self.assertAlmostEqual(float(row["v_tp_kn"]), float(row["v_trim_kn"]),
                                           delta=0.1)

    def test_more_drag_loses_more_speed(self):
        for clean, draggy in MORE_DRAG:
            for p in PROFILES:
                if (clean, p) in self.table and (draggy, p) in self.table:
                    for angle in ANGLES:
                        self.assertGreater(loss(self.table[(draggy, p)], angle),
                                           loss(self.table[(clean, p)], angle),
                                           (clean, draggy, p, angle))

    def test_more_mass_loses_the_most(self):
        # Heavier loses more everywhere; from 30 deg on the 60 000 -> 80 000 lb step costs more
        # than the 0 -> 0.01 drag step at the same speed and profile, and so it does on
        # average over every climb angle (at 15 deg in profile D at 600 kn the two are within
        # 0.1 kn: docs/velocity_bleed_off.md).
        mass_effects, drag_effects = [], []
        for (light, heavy), (clean, _) in zip(MORE_MASS, MORE_DRAG):
            for p in PROFILES:
                keys = [(light, p), (heavy, p), (clean, p)]
                if not all(k in self.table for k in keys):
                    continue
                for angle in ANGLES:
                    mass = loss(self.table[(heavy, p)], angle) - loss(self.table[(light, p)], angle)
                    drag = loss(self.table[(light, p)], angle) - loss(self.table[(clean, p)], angle)
                    self.assertGreater(mass, 0.0, (light, heavy, p, angle))
                    if angle != "15":
                        self.assertGreater(mass, drag, (light, heavy, clean, p, angle))
                    mass_effects.append(mass)
                    drag_effects.append(drag)
        self.assertGreater(len(mass_effects), 0)
        self.assertGreater(sum(mass_effects) / len(mass_effects),
                           sum(drag_effects) / len(drag_effects))


if __name__ == "__main__":
    unittest.main()
