# SPDX-License-Identifier: BSD-3-Clause
"""The joint selection (Joints) and the per-joint parameters (JointParameters) through
ParaView's proxies: the joints listed before any update, each joint given the parameters
of another golden case of the same recording gives that case's output, joints left out
pass through unchanged, and unknown names are errors."""
import os
import sys
import unittest

from jitter_test_support import (arguments, fetch_step, golden_cases, load_plugin, points_of,
                                 read_table)

PLUGIN, GOLDEN, _ = arguments()
simple = load_plugin(PLUGIN)
INPUT = os.path.join(GOLDEN, "steady30.tsv")
JOINTS = ["Head", "Neck", "HandLeft", "HandRight", "FootLeft"]


class JointChoices(unittest.TestCase):
    def setUp(self):
        self.reader = simple.JointSequenceReader(FileName=INPUT)
        self.filter = simple.JitterCorrection(Input=self.reader)

    def tearDown(self):
        simple.Delete(self.filter)
        simple.Delete(self.reader)

    def test_the_joints_are_listed_before_any_update_and_all_chosen(self):
        self.filter.UpdatePipelineInformation()
        self.assertEqual(list(self.filter.GetProperty("JointInfo")),
                         [v for name in JOINTS for v in (name, "1")])
        self.assertEqual(list(self.filter.Joints), JOINTS)
        self.assertEqual(list(self.filter.Joints.Available), JOINTS)

    def test_each_joint_with_its_own_parameters_is_its_golden_case(self):
        cases = [c for c in golden_cases(GOLDEN, "default")
                 if c["input"] == "steady30.tsv" and c["window_unit"] == "poses"]
        self.assertGreaterEqual(len(cases), 3)
        values = []
        for j, name in enumerate(JOINTS):
            case = cases[j % len(cases)]
            values += [name, repr(case["velocity_threshold"]), str(case["window"])]
        self.filter.VelocityThreshold = 9.0
        self.filter.Window = 7
        self.filter.JointParameters = values
        expected = [read_table(os.path.join(GOLDEN, c["expected"])) for c in cases]
        times = list(self.reader.TimestepValues)
        worst = 0.0
        for p, t in enumerate(times):
            points = points_of(fetch_step(self.filter, t))
            for j in range(len(JOINTS)):
                want = expected[j % len(cases)][1][p][3 * j:3 * j + 3]
                worst = max(worst, max(abs(a - b) for a, b in zip(points[j], want)))
        self.assertLessEqual(worst, 1e-9)

    def test_joints_left_out_pass_through_unchanged(self):
        self.filter.Joints = ["Head", "HandLeft"]
        times = list(self.reader.TimestepValues)
        source = [points_of(fetch_step(self.reader, t)) for t in times]
        corrected = [fetch_step(self.filter, t) for t in times]
        names = corrected[0].GetFieldData().GetAbstractArray("CorrectedJoints")
        self.assertEqual([names.GetValue(i) for i in range(names.GetNumberOfValues())],
                         ["Head", "HandLeft"])
        changed = set()
        for p, data in enumerate(corrected):
            labels = data.GetPointData().GetArray("ArtifactType")
            for j, point in enumerate(points_of(data)):
                if JOINTS[j] not in ("Head", "HandLeft"):
                    self.assertEqual(point, source[p][j])
                    self.assertEqual(labels.GetValue(j), 0)
                elif point != source[p][j]:
                    changed.add(JOINTS[j])
        self.assertEqual(changed, {"Head", "HandLeft"})

    def test_an_unknown_joint_is_an_error_and_gives_no_output(self):
        self.filter.JointParameters = ["Tail", "2", ""]
        self.assertEqual(fetch_step(self.filter, 0.0).GetNumberOfPoints(), 0)
        self.filter.JointParameters = []
        self.assertEqual(fetch_step(self.filter, 0.0).GetNumberOfPoints(), 5)


class SpeedPercentiles(unittest.TestCase):
    """The third output, Speed Percentiles, fetched through ParaView's proxies: NumPy's
    percentiles of the sample (sample_recording_speeds.tsv), each joint's threshold."""

    def test_the_sample_as_numpy_computes_it(self):
        data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")
        with open(os.path.join(data, "sample_recording_speeds.tsv")) as handle:
            lines = handle.read().splitlines()
        header = lines[0].split("\t")
        expected = [dict(zip(header, line.split("\t"))) for line in lines[1:]]
        reader = simple.JointSequenceReader(
            FileName=os.path.join(data, "sample_recording.tsv"))
        corrector = simple.JitterCorrection(Input=reader, JointParameters=["Head", "0.5", ""])
        from paraview import servermanager
        corrector.UpdatePipeline(reader.TimestepValues[0])
        table = servermanager.Fetch(corrector, None, None, 2)
        simple.Delete(corrector)
        simple.Delete(reader)
        self.assertEqual(table.GetNumberOfRows(), len(expected))
        for r, want in enumerate(expected):
            self.assertEqual(table.GetColumnByName("JointName").GetValue(r), want["Joint"])
            for column in ("Percentile50", "Percentile90", "Percentile99", "Percentile99_9",
                           "Maximum"):
                self.assertEqual(table.GetColumnByName(column).GetValue(r),
                                 float(want[column]), (want["Joint"], column))
            threshold = table.GetColumnByName("VelocityThreshold").GetValue(r)
            self.assertEqual(threshold, 0.5 if want["Joint"] == "Head" else 1.0)
            if want["Joint"] != "Head":
                self.assertEqual(table.GetColumnByName("StepsAboveThreshold").GetValue(r),
                                 int(want["StepsAboveOne"]))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
