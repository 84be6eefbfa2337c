# SPDX-License-Identifier: BSD-3-Clause
"""The reference toolbox's formats through paraview.simple: a golden recording saved by
SaveData as JSON, XLSX, MAT and a folder of JSON frames, opened again with OpenDataFile
(the reader the file dialog would pick; every file of the numbered series for the frames),
corrected and saved, gives byte for byte the table the recording itself gives, and the
corrected recording saved in the format reads back to it too. The whole recording comes with
one reader execution, frames aside (their tracking states make them go pose by pose)."""
import glob
import os
import shutil
import sys
import tempfile
import unittest

from jitter_test_support import arguments, load_plugin

PLUGIN, GOLDEN, _ = arguments()
simple = load_plugin(PLUGIN)


def read(path):
    with open(path, "rb") as handle:
        return handle.read()


class ToolboxFormats(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-pv-formats-")
        self.source = os.path.join(GOLDEN, "steady30.tsv")

    def tearDown(self):
        for proxy in list(simple.GetSources().values()):
            simple.Delete(proxy)
        shutil.rmtree(self.folder)

    def path(self, name):
        return os.path.join(self.folder, name)

    def corrected_table(self, opened, name):
        """`opened` corrected with the defaults, saved as a table; its bytes."""
        corrector = simple.JitterCorrection(Input=opened)
        simple.SaveData(self.path(name), proxy=corrector)
        return corrector, read(self.path(name))

    def test_every_format_gives_the_corrections_of_the_table(self):
        reader = simple.JointSequenceReader(FileName=self.source)
        _, expected = self.corrected_table(reader, "reference.tsv")
        self.assertGreater(len(expected), 10000)
        for extension in ("json", "xlsx", "mat"):
            with self.subTest(format=extension):
                copy = self.path("in." + extension)
                simple.SaveData(copy, proxy=reader)
                opened = simple.OpenDataFile(copy)
                self.assertEqual(opened.GetXMLName(), "JointSequenceReader")
                runs = []
                opened.GetClientSideObject().AddObserver("StartEvent", lambda *_: runs.append(1))
                corrector, table = self.corrected_table(opened, "from_%s.tsv" % extension)
                self.assertEqual(table, expected)
                self.assertEqual(len(runs), 1)  # the whole recording in one execution
                # The corrected recording in the format itself reads back to the same table.
                out = self.path("out." + extension)
                simple.SaveData(out, proxy=corrector)
                back = simple.OpenDataFile(out)
                simple.SaveData(self.path("back_%s.tsv" % extension), proxy=back)
                saved = read(self.path("back_%s.tsv" % extension))
                # Identical but for the history, which the second save does not add to.
                self.assertEqual(saved, expected)

    def test_a_numbered_series_of_frames_gives_the_corrections_of_the_table(self):
        reader = simple.JointSequenceReader(FileName=self.source)
        _, expected = self.corrected_table(reader, "reference.tsv")
        os.mkdir(self.path("frames"))
        writer = simple.JointSequenceWriter(Input=reader,
                                            FileName=self.path("frames/pose_*.json"))
        writer.UpdatePipeline()
        files = glob.glob(self.path("frames/pose_*.json"))
        self.assertEqual(len(files), 400)
        opened = simple.OpenDataFile(sorted(files))  # as the file dialog passes a series
        self.assertEqual(opened.GetXMLName(), "JointSequenceReader")
        self.assertEqual(len(opened.TimestepValues), 400)
        _, table = self.corrected_table(opened, "from_frames.tsv")
        self.assertEqual(table, expected)
        # The folder itself, as pvpython users may give it.
        folder = simple.JointSequenceReader(FileName=self.path("frames"))
        _, again = self.corrected_table(folder, "from_folder.tsv")
        self.assertEqual(again, expected)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
