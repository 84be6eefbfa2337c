#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin in a real ParaView window, under Xvfb, two ways:

- through the client's own Python (gui_session.py): totals, skeleton lines, the twitch
  label at its pose, the menu category, the panel's groups, the categorical colour map and
  its named labels, the joints' size, the reader executed once, and a screenshot of the render view (a PNG of the
  requested size that is not blank); the stage's progress text reaching the session's
  progress handler, a correction stopped half way then whole, the input positions beside
  the corrected ones; a state saved with non-default properties, loaded by a new client,
  saving the same file;
- through its widgets, as a user would (gui_panel_events.xml.in, played by the client's
  test player): File > Open with the Joint Sequence Reader, Filters > Temporal > Jitter
  Correction, every property's widget at its default, Apply, the totals in the
  Information panel, the artifact table in a SpreadSheet view, the colouring and the
  joints' size; then a screenshot of the whole window, panel included.

- the Joints group: a joint switched off in the checkbox list and a row of the
  per-joint parameters table (gui_joints_events.xml.in), the saved result compared with
  jitter-correct given the same choices.

    python3 test_gui_window.py PARAVIEW PLUGIN SAMPLE SCREENSHOT WINDOW_SCREENSHOT JITTER_CORRECT
"""
import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_images import png_pixels, xwd_to_png  # noqa: E402

PARAVIEW, PLUGIN, SAMPLE, SCREENSHOT, WINDOW_SCREENSHOT, JITTER_CORRECT = sys.argv[1:7]
HERE = os.path.dirname(os.path.abspath(__file__))


def start_x_server(folder):
    """An X server of our own whose screen is a file in `folder`, so that the window can be
    captured. The server picks a free display itself (-displayfd) and tells its number; it
    starts from :0, away from the numbers `xvfb-run -a` takes and gives back from :99 up, and
    it takes over a display whose lock file a killed server left behind."""
    read_end, write_end = os.pipe()
    log_path = os.path.join(folder, "xvfb.log")
    with open(log_path, "w") as log:
        server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0",
                                   "1400x900x24", "-fbdir", folder, "-nolisten", "tcp"],
                                  pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=log)
    os.close(write_end)
    told = b""
    with os.fdopen(read_end, "rb", buffering=0) as reader:
        deadline = time.time() + 20
        while not told.endswith(b"\n") and time.time() < deadline:
            ready, _, _ = select.select([reader], [], [], max(0, deadline - time.time()))
            if not ready:
                break
            piece = reader.read(16)
            if not piece:
                break  # the server ended before it had a display
            told += piece
    if told.strip().isdigit():
        return server, ":" + told.strip().decode()
    stop_x_server(server)
    with open(log_path) as log:
        raise RuntimeError("Xvfb could not start a display:\n" + log.read()[-2000:])


def stop_x_server(server):
    """Asks the server to end, so that it removes its lock file and socket; kills it only if
    it does not."""
    server.terminate()
    try:
        server.wait(timeout=10)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()


def end_session(process):
    """Ends a client that did not finish, with everything in its session: first asked, so
    that an Xvfb among them removes its lock file and socket, then killed."""
    os.killpg(process.pid, signal.SIGTERM)
    try:
        process.wait(timeout=10)
    except subprocess.TimeoutExpired:
        pass
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


class GuiWindow(unittest.TestCase):
    def test_plugin_in_the_paraview_client(self):
        self.assertTrue(shutil.which("xvfb-run"), "xvfb-run is not installed (Debian package xvfb)")
        folder = tempfile.mkdtemp(prefix="jitter-gui-")
        result_path = os.path.join(folder, "result.json")
        state = os.path.join(folder, "corrected.pvsm")
        saved = os.path.join(folder, "saved.tsv")
        reloaded = os.path.join(folder, "reloaded.tsv")
        environment = dict(os.environ, JITTER_PLUGIN=PLUGIN, JITTER_SAMPLE=SAMPLE,
                           JITTER_SCREENSHOT=SCREENSHOT, JITTER_RESULT=result_path,
                           JITTER_STATE=state, JITTER_SAVED=saved, JITTER_RELOADED=reloaded)
        result = self.run_client(["--script=" + os.path.join(HERE, "gui_session.py")],
                                 environment, result_path)
        # The state in a new client (the client's LoadState, as File > Load State); the
        # plugin found through PV_PLUGIN_PATH, as an installed plugin is.
        environment["PV_PLUGIN_PATH"] = os.path.dirname(os.path.abspath(PLUGIN))
        os.remove(result_path)
        loaded = self.run_client(["--script=" + os.path.join(HERE, "gui_state_session.py")],
                                 environment, result_path) if os.path.exists(state) else {}
        with open(saved, "rb") as first, open(reloaded, "rb") as second:
            saved_bytes, reloaded_bytes = first.read(), second.read()
        shutil.rmtree(folder)
        self.assertEqual(loaded.get("errors"), [])
        # Seconds, 0.2, Cubic, jumps left, the input positions kept.
        self.assertEqual(loaded["properties"], [1, 0.2, 2, 0, 1])
        self.assertGreater(len(saved_bytes), 1000)
        self.assertEqual(reloaded_bytes, saved_bytes)
        self.assertEqual(result["errors"], [])
        self.assertEqual(result["counts"], [6, 4, 29])
        self.assertEqual(result["lines"], 5)
        self.assertEqual(result["labels"], [1, 0, 0, 0, 0, 0])  # the head's twitch
        self.assertEqual(result["menu"], "Temporal")
        self.assertEqual(result["groups"], ["Detection", "Correction", "Data", "Joints", "Output"])
        self.assertEqual(result["categorical"], 1)
        self.assertEqual(result["annotations"], ["0", "none", "1", "twitch", "2", "jump",
                                                 "3", "held", "4", "detected"])
        self.assertEqual(len(result["colours"]), 15)
        self.assertEqual(result["point_size"], 10)
        self.assertEqual(result["reader_point_size"], 2)  # other data keep ParaView's default
        self.assertEqual(result["reader_executions"], 1)  # not one per pose
        # What the progress bar is given: the stage's name (the class name at an
        # execution's start and end, as ParaView does for every filter).
        self.assertIn("Correcting jitter", result["progress_texts"])
        self.assertEqual(result["stopped_points"], 0)
        self.assertEqual(result["points_after_stop"], 6)
        self.assertEqual(result["counts_after_stop"], [6, 4, 29])
        self.assertEqual(result["input_positions"], result["read_positions"])
        # A numbered series of Kinect frames: one entry in the file dialog, one recording.
        self.assertEqual(result["dialog_entries"], [["frame_..json", True]])
        self.assertEqual(result["series_reader"], "JointSequenceReader")
        self.assertEqual(result["series_poses"], 12)
        self.assertEqual(result["series_tracking"], [1.0, 1.0])  # Inferred at pose 3
        self.assertEqual(result["series_executions"], 1)
        self.assertEqual(len(result["input_positions"]), 6)
        width, height, colours = png_pixels(SCREENSHOT)
        self.assertEqual((width, height), (900, 600))
        self.assertGreater(len(colours), 3, "the screenshot is blank")

    def run_client(self, arguments, environment, result_path):
        """The client with `arguments`, in a display of xvfb-run's; the result file its
        script wrote."""
        # A session of its own, so that a client that does not exit is killed with its
        # Xvfb at the time-out.
        process = subprocess.Popen(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", PARAVIEW,
                                    "--dr"] + arguments, env=environment,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                   start_new_session=True)
        try:
            output, _ = process.communicate(timeout=240)
        except subprocess.TimeoutExpired:
            end_session(process)
            output, _ = process.communicate()
            self.fail("the ParaView client did not finish within 240 s:\n" + output[-2000:])
        self.assertTrue(os.path.exists(result_path), output)
        with open(result_path) as handle:
            return json.load(handle)

    def play(self, template, replacements, done, folder):
        """Plays an events file in the client, in an X server of our own; returns the
        client's output once `done` exists (or the client has ended)."""
        events = os.path.join(folder, "events.xml")
        with open(os.path.join(HERE, template)) as handle:
            text = handle.read()
        for key, value in replacements.items():
            text = text.replace(key, value)
        with open(events, "w") as handle:
            handle.write(text)
        server, display = start_x_server(folder)
        environment = dict(os.environ, DISPLAY=display,
                           PV_PLUGIN_PATH=os.path.dirname(os.path.abspath(PLUGIN)))
        client = subprocess.Popen([PARAVIEW, "--dr", "--test-script=" + events, "--exit"],
                                  env=environment, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True, start_new_session=True)
        try:
            deadline = time.time() + 240
            while not os.path.exists(done) and client.poll() is None and time.time() < deadline:
                time.sleep(0.2)
            if os.path.exists(done) and replacements.get("@STATE@") == done:
                time.sleep(1.5)  # the client pauses 4 s after saving its state
                xwd_to_png(os.path.join(folder, "Xvfb_screen0"), WINDOW_SCREENSHOT)
            output, _ = client.communicate(timeout=max(10, deadline - time.time()))
        except subprocess.TimeoutExpired:
            end_session(client)
            output, _ = client.communicate()
            self.fail("the ParaView client did not finish within 240 s:\n" + output[-3000:])
        finally:
            stop_x_server(server)
        problems = [line for line in output.splitlines()
                    if "critical" in line or "Couldn't find" in line or "ERR|" in line]
        self.assertEqual(client.returncode, 0, "\n".join(problems) or output[-3000:])
        self.assertIn("Success =  true", output)
        return output

    def test_widgets_of_the_paraview_client(self):
        self.assertTrue(shutil.which("Xvfb"), "Xvfb is not installed (Debian package xvfb)")
        folder = tempfile.mkdtemp(prefix="jitter-qt-")
        state = os.path.join(folder, "session.pvsm")
        self.play("gui_panel_events.xml.in", {"@SAMPLE@": SAMPLE, "@STATE@": state}, state, folder)
        shutil.rmtree(folder)
        width, height, colours = png_pixels(WINDOW_SCREENSHOT)
        self.assertTrue(400 < width <= 1400 and 300 < height <= 900, (width, height))
        self.assertGreater(len(colours), 20, "the window screenshot is blank")

    def test_a_c3d_opened_corrected_and_saved_in_the_client(self):
        self.assertTrue(shutil.which("Xvfb"), "Xvfb is not installed (Debian package xvfb)")
        folder = tempfile.mkdtemp(prefix="jitter-qt-c3d-")
        c3d = os.path.join(os.path.dirname(os.path.abspath(SAMPLE)), "sample_recording.c3d")
        output = os.path.join(folder, "corrected.c3d")
        self.play("gui_c3d_events.xml.in", {"@C3D@": c3d, "@OUTPUT@": output}, output, folder)
        with open(c3d, "rb") as handle:
            source = handle.read()
        with open(output, "rb") as handle:
            written = handle.read()
        shutil.rmtree(folder)
        # The source with the corrected samples replaced: same size, same header and
        # parameters, 8-byte points that differ marked processed (a zero residual word).
        self.assertEqual(len(written), len(source))
        self.assertEqual(written[:1024], source[:1024])
        frame = (4 * 6 + 2 * 4) * 2
        changed = 0
        for f in range(300):
            for p in range(6):
                at = 1024 + f * frame + 8 * p
                if written[at:at + 8] != source[at:at + 8]:
                    changed += 1
                    self.assertEqual(written[at + 6:at + 8], b"\0\0")
            at = 1024 + f * frame + 48
            self.assertEqual(written[at:at + 16], source[at:at + 16])  # the analog samples
        self.assertTrue(0 < changed <= 29, changed)

    def test_joints_chosen_and_given_parameters_in_the_panel(self):
        self.assertTrue(shutil.which("Xvfb"), "Xvfb is not installed (Debian package xvfb)")
        folder = tempfile.mkdtemp(prefix="jitter-qt-joints-")
        output = os.path.join(folder, "from-the-panel.tsv")
        self.play("gui_joints_events.xml.in", {"@SAMPLE@": SAMPLE, "@OUTPUT@": output}, output,
                  folder)
        deadline = time.time() + 20
        while time.time() < deadline and not os.path.getsize(output):
            time.sleep(0.2)
        with open(output, "rb") as handle:
            written = handle.read()
        # The same choices through the command line, and none.
        chosen = os.path.join(folder, "chosen.tsv")
        plain = os.path.join(folder, "plain.tsv")
        subprocess.run([JITTER_CORRECT, SAMPLE, chosen, "--quiet",
                        "--joints", "Neck,SpineBase,HandLeft,HandRight,FootLeft",
                        "--joint-threshold", "HandRight=5"], check=True)
        subprocess.run([JITTER_CORRECT, SAMPLE, plain, "--quiet"], check=True)
        with open(chosen, "rb") as handle:
            expected = handle.read()
        with open(plain, "rb") as handle:
            uncustomised = handle.read()
        shutil.rmtree(folder)
        self.assertNotEqual(expected, uncustomised)  # the choices change the correction
        self.assertEqual(written, expected)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
