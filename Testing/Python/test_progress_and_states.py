# SPDX-License-Identifier: BSD-3-Clause
"""Through ParaView's own machinery (paraview.simple, the session's progress handler, state
files and traces), as pvpython users and the ParaView client meet it:

- the stages' progress texts reach ParaView's progress handler, which the client's progress
  bar shows;
- a correction stopped from a progress observer gives an empty output and no error, and the
  next update gives the whole result;
- KeepInputPositions gives the input beside the correction (InputPosition);
- a .pvsm state and a Python state of the reader and the filter with non-default properties,
  loaded in a new pvpython, save the same file; so does a Python trace of opening the
  recording and applying the filter, replayed in a new pvpython.

    pvpython test_progress_and_states.py PLUGIN GOLDEN_DIR PVPYTHON
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from jitter_test_support import arguments, fetch_step, load_plugin, points_of

PLUGIN, GOLDEN, EXTRA = arguments()
PVPYTHON = EXTRA[0]
simple = load_plugin(PLUGIN)
from paraview import servermanager  # noqa: E402

SOURCE = os.path.join(GOLDEN, "steady30.tsv")


def corrected_file(proxy, path):
    simple.SaveData(path, proxy=proxy)
    with open(path, "rb") as handle:
        return handle.read()


def in_new_pvpython(script):
    """Runs `script` in a pvpython of its own with the plugin loaded; its stdout."""
    prologue = ("from paraview import simple\n"
                "simple.LoadPlugin(%r, ns=vars(simple))\n"
                "from paraview.simple import *\n" % PLUGIN)
    result = subprocess.run([PVPYTHON, "-c", prologue + script], capture_output=True,
                            text=True, timeout=300)
    if result.returncode != 0:
        raise AssertionError("pvpython failed:\n" + result.stdout + result.stderr)
    return result.stdout


class Progress(unittest.TestCase):
    def setUp(self):
        self.reader = simple.JointSequenceReader(FileName=SOURCE)
        self.corrector = simple.JitterCorrection(Input=self.reader)
        self.folder = tempfile.mkdtemp(prefix="jitter-pv-")

    def tearDown(self):
        simple.Delete(self.corrector)
        simple.Delete(self.reader)
        shutil.rmtree(self.folder)

    def test_the_stages_reach_paraviews_progress_handler(self):
        import time
        handler = servermanager.ActiveConnection.Session.GetProgressHandler()
        interval = handler.GetProgressInterval()
        # The handler passes on one report per interval (10 ms at least): the filter and
        # the writer are slowed down here so that each of their reports is one.
        handler.SetProgressInterval(0.01)
        slow = [(p.GetClientSideObject(), p.GetClientSideObject().AddObserver(
            "ProgressEvent", lambda *_: time.sleep(0.02))) for p in (self.corrector,)]
        seen = []
        tag = handler.AddObserver("ProgressEvent", lambda h, _: seen.append(
            (h.GetLastProgressText(), h.GetLastProgress())))
        try:
            self.corrector.UpdatePipeline(0.0)
            # A short recording: its start and its end (the C++ tests see the poses between).
            correcting = [p for t, p in seen if t == "Correcting jitter"]
            self.assertGreaterEqual(len(correcting), 2, seen)
            self.assertEqual(correcting, sorted(correcting))
            self.assertEqual((correcting[0], correcting[-1]), (0, 100))
            del seen[:]
            writer = simple.JointSequenceWriter(Input=self.corrector,
                                                FileName=os.path.join(self.folder, "saved.tsv"))
            slow.append((writer.GetClientSideObject(), writer.GetClientSideObject().AddObserver(
                "ProgressEvent", lambda *_: time.sleep(0.02))))
            writer.UpdatePipeline()
            writing = [p for t, p in seen if t == "Writing saved.tsv"]
            self.assertTrue(writing and writing[-1] == 100, seen)
            simple.Delete(writer)
        finally:
            handler.RemoveObserver(tag)
            handler.SetProgressInterval(interval)
            for algorithm, observer in slow:
                algorithm.RemoveObserver(observer)

    def test_a_stopped_correction_then_the_whole_result(self):
        expected = fetch_step(self.corrector, 1.0)
        expected_points = points_of(expected)
        twitches = expected.GetFieldData().GetArray("NumberOfTwitches").GetValue(0)
        self.corrector.VelocityThreshold = 0.8  # a new correction, stopped half way
        algorithm = self.corrector.GetClientSideObject()
        stops = []

        def stop_at_half(caller, _event):
            text = caller.GetProgressText() or ""
            if not stops and text == "Correcting jitter" and caller.GetProgress() >= 0.5:
                stops.append(caller.GetProgress())
                caller.SetAbortExecute(1)

        tag = algorithm.AddObserver("ProgressEvent", stop_at_half)
        errors = []
        error_tag = algorithm.AddObserver("ErrorEvent", lambda *_: errors.append(1))
        try:
            # What the update left (Fetch would update again: a stopped filter is out of
            # date).
            self.corrector.UpdatePipeline(1.0)
            stopped = algorithm.GetOutputDataObject(0)
            self.assertEqual(len(stops), 1)
            self.assertEqual(stopped.GetNumberOfPoints(), 0)
            self.assertEqual(errors, [])
            # The next update, nothing changed since: the whole result for 0.8 m/s, and
            # back at 1 m/s the first one, to the bit.
            again = fetch_step(self.corrector, 1.0)
            self.assertEqual(again.GetNumberOfPoints(), 5)
            self.corrector.VelocityThreshold = 1.0
            back = fetch_step(self.corrector, 1.0)
            self.assertEqual(points_of(back), expected_points)
            self.assertEqual(back.GetFieldData().GetArray("NumberOfTwitches").GetValue(0),
                             twitches)
        finally:
            algorithm.RemoveObserver(tag)
            algorithm.RemoveObserver(error_tag)

    def test_keep_input_positions(self):
        self.assertEqual(self.corrector.KeepInputPositions, 0)
        self.assertIsNone(fetch_step(self.corrector, 0.0).GetPointData().GetArray("InputPosition"))
        self.corrector.KeepInputPositions = 1
        differing = 0
        for time in list(self.reader.TimestepValues)[:120]:
            corrected = fetch_step(self.corrector, time)
            before = corrected.GetPointData().GetArray("InputPosition")
            self.assertEqual(before.GetNumberOfComponents(), 3)
            read = points_of(fetch_step(self.reader, time))
            self.assertEqual([before.GetTuple3(i) for i in range(5)], read)
            differing += sum(1 for a, b in zip(points_of(corrected), read) if a != b)
        self.assertGreater(differing, 0)  # steady30 twitches in its first four seconds


# Non-default properties of every kind: numbers, enumerations, booleans, the joint
# selection and the per-joint parameters.
SETTINGS = """
corrector.VelocityThreshold = 0.75
corrector.Window = 0.2
corrector.WindowUnit = "Seconds"
corrector.InterpolationMethod = "Cubic"
corrector.CorrectJumps = 0
corrector.KeepInputPositions = 1
corrector.Joints = ["Head", "Neck", "HandRight", "FootLeft"]
corrector.JointParameters = ["HandRight", "2", "", "Head", "", "0.1"]
"""


class States(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-pv-")
        self.reader = simple.JointSequenceReader(registrationName="recording", FileName=SOURCE)
        self.reader.TimeUnit = "Seconds"
        corrector = simple.JitterCorrection(registrationName="corrected", Input=self.reader)
        exec(SETTINGS, {"corrector": corrector})
        self.corrector = corrector
        self.expected = corrected_file(corrector, os.path.join(self.folder, "expected.tsv"))
        default = simple.JitterCorrection(Input=self.reader)
        # The settings matter: the defaults give another file.
        self.assertNotEqual(corrected_file(default, os.path.join(self.folder, "default.tsv")),
                            self.expected)
        simple.Delete(default)

    def tearDown(self):
        simple.Delete(self.corrector)
        simple.Delete(self.reader)
        shutil.rmtree(self.folder)

    def saved_by(self, loading):
        """What a new pvpython saves from the filter after running `loading`."""
        target = os.path.join(self.folder, "loaded.tsv")
        in_new_pvpython(loading + "\nSaveData(%r, proxy=FindSource('corrected'))\n" % target)
        with open(target, "rb") as handle:
            return handle.read()

    def test_a_pvsm_state(self):
        state = os.path.join(self.folder, "session.pvsm")
        simple.SaveState(state)
        self.assertEqual(self.saved_by("LoadState(%r)" % state), self.expected)

    def test_a_python_state(self):
        from paraview import smstate
        script = smstate.get_state()
        self.assertIn("JitterCorrection(", script)
        self.assertEqual(self.saved_by(script), self.expected)


class Trace(unittest.TestCase):
    def test_a_trace_of_opening_and_correcting_replays(self):
        from paraview import smtrace
        folder = tempfile.mkdtemp(prefix="jitter-pv-")
        try:
            smtrace.start_trace()
            # As the client traces File > Open and Apply: the properties given on creation.
            reader = simple.JointSequenceReader(registrationName="recording", FileName=SOURCE)
            corrector = simple.JitterCorrection(registrationName="corrected", Input=reader,
                                                VelocityThreshold=0.6, InterpolationMethod="PCHIP",
                                                KeepInputPositions=1)
            simple.Show(corrector)
            trace = smtrace.stop_trace()
            self.assertIn("JitterCorrection(", trace)
            self.assertIn("0.6", trace)
            expected = corrected_file(corrector, os.path.join(folder, "expected.tsv"))
            target = os.path.join(folder, "replayed.tsv")
            in_new_pvpython(trace + "\nSaveData(%r, proxy=FindSource('corrected'))\n" % target)
            with open(target, "rb") as handle:
                self.assertEqual(handle.read(), expected)
            simple.Delete(corrector)
            simple.Delete(reader)
        finally:
            shutil.rmtree(folder)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
