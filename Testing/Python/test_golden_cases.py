# SPDX-License-Identifier: BSD-3-Clause
"""Through the plugin as a user scripts it: Joint Sequence Reader -> Jitter Correction on
every golden case of the implemented methods; every time step within 1e-9 m of the
expected table, and the three totals equal."""
import os
import sys
import unittest

from jitter_test_support import (arguments, field_value, fetch_step, golden_cases, load_plugin,
                                 points_of, read_table)

PLUGIN, GOLDEN, _ = arguments()
simple = load_plugin(PLUGIN)
UNITS = {"poses": "Poses", "s": "Seconds", "ms": "Milliseconds"}
METHODS = {"default": "Default", "linear": "Linear", "cubic": "Cubic", "pchip": "PCHIP",
           "akima": "Akima", "interp1d_linear": "Linear", "interp1d_cubic": "Cubic",
           "interp1d_nearest": "Nearest", "interp1d_nearest-up": "Nearest Up",
           "interp1d_previous": "Previous", "interp1d_next": "Next", "interp1d_zero": "Zero",
           "interp1d_slinear": "SLinear", "interp1d_quadratic": "Quadratic"}


class GoldenCases(unittest.TestCase):
    def check_case(self, case):
        times, expected, names = read_table(os.path.join(GOLDEN, case["expected"]))
        reader = simple.JointSequenceReader(FileName=os.path.join(GOLDEN, case["input"]))
        self.assertEqual(len(reader.TimestepValues), case["poses"])
        corrector = simple.JitterCorrection(Input=reader)
        corrector.VelocityThreshold = case["velocity_threshold"]
        corrector.Window = case["window"]
        corrector.WindowUnit = UNITS[case["window_unit"]]
        corrector.InterpolationMethod = METHODS[case["method"]]
        self.assertEqual(len(corrector.TimestepValues), case["poses"])
        worst = 0.0
        for p, t in enumerate(reader.TimestepValues):
            data = fetch_step(corrector, t)
            got = points_of(data)
            self.assertEqual(len(got), case["joints"])
            for j, xyz in enumerate(got):
                for a in range(3):
                    worst = max(worst, abs(xyz[a] - expected[p][3 * j + a]))
            if p == 0:
                self.assertEqual(field_value(data, "NumberOfJumps"), case["jumps"])
                self.assertEqual(field_value(data, "NumberOfTwitches"), case["twitches"])
                self.assertEqual(field_value(data, "NumberOfCorrectedPoints"),
                                 case["corrected_points"])
        self.assertLessEqual(worst, 1e-9, "%s: largest difference %g m" % (case["expected"], worst))
        simple.Delete(corrector)
        simple.Delete(reader)

    def test_every_implemented_case(self):
        cases = [c for c in golden_cases(GOLDEN) if c["method"] in METHODS]
        self.assertEqual(len(cases), len(golden_cases(GOLDEN)))
        for case in cases:
            with self.subTest(case=case["expected"]):
                self.check_case(case)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
