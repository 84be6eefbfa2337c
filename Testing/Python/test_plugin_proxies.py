# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's proxies as pvpython users see them: names, properties, defaults,
enumerations, documentation, menu category, and how bad input is reported."""
import os
import shutil
import sys
import tempfile
import unittest

from jitter_test_support import arguments, fetch_step, field_value, load_plugin

PLUGIN, GOLDEN, EXTRA = arguments()
if "--from-plugin-path" in EXTRA:
    # Found through PV_PLUGIN_PATH, not LoadPlugin: the proxies must exist already.
    from paraview import simple
else:
    simple = load_plugin(PLUGIN)
from paraview import servermanager


class Proxies(unittest.TestCase):
    def setUp(self):
        self.reader = simple.JointSequenceReader(FileName=os.path.join(GOLDEN, "steady30.tsv"))
        self.corrector = simple.JitterCorrection(Input=self.reader)

    def tearDown(self):
        simple.Delete(self.corrector)
        simple.Delete(self.reader)

    def test_properties_and_defaults(self):
        c = self.corrector
        self.assertEqual(c.VelocityThreshold, 1.0)
        self.assertEqual(c.Window, 5.0)
        self.assertEqual(c.WindowUnit, "Poses")
        self.assertEqual(c.InterpolationMethod, "Default")
        self.assertEqual(c.CorrectTwitches, 1)
        self.assertEqual(c.CorrectJumps, 1)
        self.assertEqual(c.LengthUnit, "Auto")
        self.assertEqual(c.TreatZerosAsMissing, 0)
        self.assertEqual(c.GetProperty("InterpolationMethod").Available,
                         ["Default", "Linear", "Cubic", "PCHIP", "Akima", "Nearest",
                          "Nearest Up", "Previous", "Next", "Zero", "SLinear", "Quadratic"])
        self.assertEqual(c.GetProperty("WindowUnit").Available,
                         ["Poses", "Seconds", "Milliseconds"])
        self.assertEqual(c.GetProperty("LengthUnit").Available,
                         ["Auto", "Meters", "Centimeters", "Millimeters"])
        self.assertEqual(len(c.TimestepValues), 400)

    def test_reader_time_unit(self):
        r = self.reader
        self.assertEqual(r.TimeUnit, "Auto")
        self.assertEqual(r.GetProperty("TimeUnit").Available,
                         ["Auto", "Seconds", "Milliseconds", "Microseconds", "100 Nanoseconds"])
        in_seconds = list(r.TimestepValues)
        self.assertAlmostEqual(in_seconds[1] - in_seconds[0], 1 / 30.0, places=9)
        r.TimeUnit = "Milliseconds"
        r.UpdatePipelineInformation()
        self.assertEqual(list(r.TimestepValues), [t / 1000 for t in in_seconds])

    def test_every_property_is_documented(self):
        proxy = self.corrector.SMProxy
        names = ["VelocityThreshold", "Window", "WindowUnit", "InterpolationMethod",
                 "CorrectTwitches", "CorrectJumps", "LengthUnit", "TreatZerosAsMissing"]
        units = {"VelocityThreshold": "m/s", "Window": "poses, s or ms",
                 "WindowUnit": "seconds or milliseconds", "InterpolationMethod": "length unit",
                 "CorrectTwitches": "on/off", "CorrectJumps": "on/off",
                 "LengthUnit": "m, cm or mm", "TreatZerosAsMissing": "on/off"}
        for name in names:
            documentation = proxy.GetProperty(name).GetDocumentation()
            self.assertIsNotNone(documentation, name)
            text = documentation.GetDescription().strip()
            self.assertGreater(len(text), 20, name)
            self.assertNotIn("\n", text, name + ": one line")  # a tooltip, not a paragraph
            self.assertIn(units[name], text, name + ": states its unit")

    def test_shown_in_the_temporal_menu(self):
        prototype = servermanager.ProxyManager().SMProxyManager.GetPrototypeProxy(
            "filters", "JitterCorrection")
        hints = prototype.GetHints()
        menu = hints.FindNestedElementByName("ShowInMenu")
        self.assertIsNotNone(menu)
        self.assertEqual(menu.GetAttribute("category"), "Temporal")
        self.assertEqual(prototype.GetXMLLabel(), "Jitter Correction")

    def test_properties_drive_the_filter(self):
        self.corrector.VelocityThreshold = 1.0
        self.corrector.Window = 5
        data = fetch_step(self.corrector, 0.0)
        self.assertEqual(field_value(data, "NumberOfJumps"), 46)
        self.corrector.CorrectJumps = 0
        data = fetch_step(self.corrector, 0.0)
        self.assertEqual(field_value(data, "NumberOfJumps"), 0)
        labels = data.GetPointData().GetArray("ArtifactType")
        self.assertIsNotNone(labels)
        self.assertIsNotNone(data.GetPointData().GetArray("Speed"))
        self.assertIsNotNone(data.GetPointData().GetArray("Missing"))
        self.assertEqual(data.GetPointData().GetAbstractArray("JointName").GetValue(0), "Head")

    def test_artifact_table_on_the_second_port(self):
        self.corrector.UpdatePipeline(0.0)
        table = servermanager.Fetch(self.corrector, idx=1)
        self.assertEqual(table.GetClassName(), "vtkTable")
        columns = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
        self.assertEqual(columns, ["Joint", "JointName", "Type", "FirstPose", "LastPose",
                                   "StartTime", "EndTime", "PeakSpeed", "VelocityThreshold",
                                   "Window"])
        # Every joint corrected with the filter's own values.
        for name, value in (("VelocityThreshold", self.corrector.VelocityThreshold),
                            ("Window", self.corrector.Window)):
            column = table.GetColumnByName(name)
            self.assertEqual({column.GetValue(r) for r in range(table.GetNumberOfRows())},
                             {value})
        types = table.GetColumnByName("Type")
        kinds = [types.GetValue(r) for r in range(table.GetNumberOfRows())]
        self.assertEqual(kinds.count("jump"), 46)
        self.assertEqual(kinds.count("twitch"), 24)
        first, last = table.GetColumnByName("FirstPose"), table.GetColumnByName("LastPose")
        corrected = sum(last.GetValue(r) - first.GetValue(r) + 1
                        for r in range(table.GetNumberOfRows()) if kinds[r] in ("jump", "twitch"))
        self.assertEqual(corrected, 226)

    def count_reader_executions(self):
        runs = []
        self.reader.GetClientSideObject().AddObserver("StartEvent", lambda *_: runs.append(1))
        return runs

    def test_the_recording_reaches_the_filter_in_one_reader_execution(self):
        # ParaView puts a filter of its own after every source: the whole recording must
        # still reach the correction with the first pose, not one pose per execution.
        runs = self.count_reader_executions()
        self.corrector.UpdatePipeline(0.0)
        self.assertEqual(len(runs), 1)
        last = self.corrector.TimestepValues[-1]
        self.corrector.UpdatePipeline(last)
        self.corrector.VelocityThreshold = 0.5
        self.corrector.UpdatePipeline(last)
        self.assertEqual(len(runs), 1)

    def test_saving_the_corrected_recording_runs_the_reader_once(self):
        folder = tempfile.mkdtemp(prefix="jitter-pv-")
        try:
            runs = self.count_reader_executions()
            path = os.path.join(folder, "corrected.tsv")
            simple.SaveData(path, proxy=self.corrector)
            self.assertEqual(len(runs), 1)
            with open(path) as handle:
                self.assertEqual(sum(1 for line in handle if line[:1].isdigit()), 400)
        finally:
            shutil.rmtree(folder)

    def test_invalid_threshold_gives_an_empty_output(self):
        self.corrector.VelocityThreshold = 0.0
        data = fetch_step(self.corrector, 0.0)
        self.assertEqual(data.GetNumberOfPoints(), 0)

    def test_reader_reports_a_malformed_file(self):
        folder = tempfile.mkdtemp(prefix="jitter-pv-")
        try:
            path = os.path.join(folder, "bad.tsv")
            with open(path, "w") as handle:
                handle.write("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n0.1\t1\tx\t3\n")
            reader = simple.JointSequenceReader(FileName=path)
            data = fetch_step(reader, 0.0)
            self.assertEqual(data.GetNumberOfPoints(), 0)
            simple.Delete(reader)
        finally:
            shutil.rmtree(folder)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
