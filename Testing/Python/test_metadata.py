# SPDX-License-Identifier: BSD-3-Clause
"""A recording's metadata as pvpython users see it: every key and value in the data
information ParaView's Information panel shows, and in the fetched data; the correction
recorded in processing_steps; written back in order by the writer, where the reference
toolbox (ast.literal_eval) reads the history back."""
import ast
import os
import shutil
import sys
import tempfile
import unittest

from jitter_test_support import arguments, fetch_step, load_plugin

PLUGIN, GOLDEN, _ = arguments()
simple = load_plugin(PLUGIN)

TRIM = "[{'processing_type': 'trim', 'start': 0.5}]"


def shown(proxy, name):
    """The string values the Information panel shows for the field array `name`."""
    info = proxy.GetDataInformation().DataInformation.GetFieldDataInformation()
    array = info.GetArrayInformation(name)
    if array is None:
        return None
    return [array.GetStringValue(i) for i in range(array.GetNumberOfStringValues())]


class Metadata(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-pv-")
        with open(os.path.join(GOLDEN, "steady30.tsv")) as handle:
            table = handle.read()
        self.input = os.path.join(self.folder, "in.tsv")
        with open(self.input, "w") as handle:
            handle.write("Subject\tanna\nDate recording\t2024-03-01 10:15:00\n"
                         "processing_steps\t" + TRIM + "\nsystem\tkinect\n" + table)

    def tearDown(self):
        shutil.rmtree(self.folder)

    def test_shown_corrected_and_written_back(self):
        reader = simple.JointSequenceReader(FileName=self.input)
        reader.UpdatePipeline(reader.TimestepValues[0])
        self.assertEqual(shown(reader, "RecordingMetadataKeys"),
                         ["Subject", "Date recording", "processing_steps", "system"])
        self.assertEqual(shown(reader, "Subject"), ["anna"])
        self.assertEqual(shown(reader, "Date recording"), ["2024-03-01 10:15:00"])
        self.assertEqual(shown(reader, "processing_steps"), [TRIM])

        corrector = simple.JitterCorrection(Input=reader, Window=0.2, WindowUnit="Seconds",
                                            InterpolationMethod="Nearest Up")
        time = reader.TimestepValues[10]
        corrector.UpdatePipeline(time)
        entry = {"processing_type": "correct_jitter", "velocity_threshold": 1.0,
                 "window": 0.2, "window_unit": "s", "method": "interp1d_nearest-up",
                 "correct_twitches": True, "correct_jumps": True}
        steps = shown(corrector, "processing_steps")
        self.assertEqual(len(steps), 1)
        self.assertEqual(ast.literal_eval(steps[0]),
                         [{"processing_type": "trim", "start": 0.5}, entry])
        data = fetch_step(corrector, time)
        self.assertEqual(data.GetFieldData().GetAbstractArray("system").GetValue(0), "kinect")
        self.assertEqual(data.GetFieldData().GetAbstractArray("processing_steps").GetValue(0),
                         steps[0])

        target = os.path.join(self.folder, "out.tsv")
        writer = simple.JointSequenceWriter(Input=corrector, FileName=target)
        writer.UpdatePipeline()
        with open(target) as handle:
            lines = handle.read().split("\n")
        self.assertEqual(lines[:2], ["Subject\tanna", "Date recording\t2024-03-01 10:15:00"])
        self.assertEqual(lines[2].split("\t", 1)[0], "processing_steps")
        self.assertEqual(ast.literal_eval(lines[2].split("\t", 1)[1]),
                         [{"processing_type": "trim", "start": 0.5}, entry])
        self.assertEqual(lines[3], "system\tkinect")
        self.assertTrue(lines[4].startswith("Timestamp\t"))
        for proxy in (writer, corrector, reader):
            simple.Delete(proxy)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
