# SPDX-License-Identifier: BSD-3-Clause
"""Joint Sequence Reader -> Joint Sequence Writer -> Joint Sequence Reader gives back the
same recording bit for bit, in both separators; the corrected recording written by the
writer equals the golden table; a C3D is written back byte for byte when nothing is
corrected, and with only the corrected samples changed when something is."""
import os
import shutil
import sys
import tempfile
import unittest

from jitter_test_support import arguments, fetch_step, load_plugin, points_of, read_table

PLUGIN, GOLDEN, _ = arguments()
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")
simple = load_plugin(PLUGIN)


class WriterRoundTrip(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-pv-")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def every_step(self, path):
        reader = simple.JointSequenceReader(FileName=path)
        steps = [points_of(fetch_step(reader, t)) for t in reader.TimestepValues]
        times = list(reader.TimestepValues)
        simple.Delete(reader)
        return times, steps

    def test_read_write_read_is_identical(self):
        source = os.path.join(GOLDEN, "variable15.tsv")
        original = self.every_step(source)
        for name in ("copy.tsv", "copy.csv"):
            target = os.path.join(self.folder, name)
            reader = simple.JointSequenceReader(FileName=source)
            writer = simple.JointSequenceWriter(Input=reader, FileName=target)
            writer.UpdatePipeline()
            simple.Delete(writer)
            simple.Delete(reader)
            self.assertEqual(self.every_step(target), original, name)
            # The text itself parses to the same doubles as the original file.
            self.assertEqual(read_table(target)[:2], read_table(source)[:2])

    def test_save_data_by_extension_takes_this_writer(self):
        # SaveData (and File > Save Data) choose the writer by the file's extension, and
        # ParaView's own CSV writer claims .csv and .tsv too: the whole recording must
        # still come out, every pose, in this project's format.
        source = os.path.join(GOLDEN, "variable15.tsv")
        original = self.every_step(source)
        for name in ("saved.tsv", "saved.csv"):
            target = os.path.join(self.folder, name)
            reader = simple.JointSequenceReader(FileName=source)
            simple.SaveData(target, proxy=reader)
            simple.Delete(reader)
            self.assertEqual(self.every_step(target), original, name)

    def test_writer_saves_the_corrected_recording(self):
        target = os.path.join(self.folder, "corrected.tsv")
        reader = simple.JointSequenceReader(FileName=os.path.join(GOLDEN, "steady30.tsv"))
        corrector = simple.JitterCorrection(Input=reader, VelocityThreshold=1.0, Window=5)
        writer = simple.JointSequenceWriter(Input=corrector, FileName=target)
        writer.UpdatePipeline()
        times, rows, names = read_table(target)
        e_times, e_rows, e_names = read_table(
            os.path.join(GOLDEN, "expected", "steady30_1_5_poses_default.tsv"))
        self.assertEqual(names, e_names)
        self.assertEqual(times, e_times)
        worst = max(abs(a - b) for row, e_row in zip(rows, e_rows) for a, b in zip(row, e_row))
        self.assertLessEqual(worst, 1e-9)

    def test_a_c3d_through_paraview_simple(self):
        source = os.path.join(DATA, "sample_recording.c3d")
        with open(source, "rb") as handle:
            original = handle.read()
        reader = simple.JointSequenceReader(FileName=source)
        corrector = simple.JitterCorrection(Input=reader, VelocityThreshold=1000.0)
        same = os.path.join(self.folder, "same.c3d")
        writer = simple.JointSequenceWriter(Input=corrector, FileName=same)
        writer.UpdatePipeline()
        simple.Delete(writer)
        with open(same, "rb") as handle:
            self.assertEqual(handle.read(), original)

        corrector.VelocityThreshold = 1.0
        target = os.path.join(self.folder, "corrected.c3d")
        writer = simple.JointSequenceWriter(Input=corrector, FileName=target)
        writer.UpdatePipeline()
        simple.Delete(writer)
        wanted = [points_of(fetch_step(corrector, t)) for t in reader.TimestepValues]
        given = [points_of(fetch_step(reader, t)) for t in reader.TimestepValues]
        _, got = self.every_step(target)
        changed = 0
        for pose in range(len(wanted)):
            for joint in range(6):
                if all(w != w for w in wanted[pose][joint]):  # the dropout, missing throughout
                    self.assertTrue(all(v != v for v in given[pose][joint] + got[pose][joint]))
                    continue
                if wanted[pose][joint] == given[pose][joint]:
                    self.assertEqual(got[pose][joint], given[pose][joint])
                    continue
                changed += 1
                for a in range(3):  # to the nearest step of the file's 0.1 mm
                    self.assertAlmostEqual(got[pose][joint][a], wanted[pose][joint][a],
                                           delta=0.0501)
        self.assertEqual(changed, 29)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
