#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin in a real ParaView window: starts the paraview client under Xvfb with
gui_session.py, and checks what the session found (totals, skeleton lines, the twitch
label at its pose, the menu category, the panel's groups) and the screenshot it saved
(a PNG of the requested size that is not blank).

    python3 test_gui_window.py PARAVIEW PLUGIN SAMPLE SCREENSHOT
"""
import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

PARAVIEW, PLUGIN, SAMPLE, SCREENSHOT = sys.argv[1:5]


def png_pixels(path):
    """(width, height, set of distinct RGB triples) of an 8-bit RGB or RGBA PNG."""
    with open(path, "rb") as handle:
        data = handle.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    offset, chunks, header = 8, [], None
    while offset < len(data):
        length, kind = struct.unpack(">I4s", data[offset:offset + 8])
        body = data[offset + 8:offset + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            chunks.append(body)
        offset += 12 + length
    width, height, depth, color = header[0], header[1], header[2], header[3]
    channels = {2: 3, 6: 4}[color]
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    colours, previous, position = set(), bytearray(stride), 0
    for _ in range(height):
        kind = raw[position]
        line = bytearray(raw[position + 1:position + 1 + stride])
        position += 1 + stride
        for i in range(stride):  # undo the PNG row filters
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        for x in range(0, stride, channels * 7):
            colours.add(bytes(line[x:x + 3]))
        previous = line
    assert depth == 8
    return width, height, colours


class GuiWindow(unittest.TestCase):
    def test_plugin_in_the_paraview_client(self):
        if not shutil.which("xvfb-run"):
            self.skipTest("no display server can be started: xvfb-run is not installed")
        folder = tempfile.mkdtemp(prefix="jitter-gui-")
        result_path = os.path.join(folder, "result.json")
        environment = dict(os.environ, JITTER_PLUGIN=PLUGIN, JITTER_SAMPLE=SAMPLE,
                           JITTER_SCREENSHOT=SCREENSHOT, JITTER_RESULT=result_path)
        session = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gui_session.py")
        # A session of its own, so that a client that does not exit is killed with its
        # Xvfb at the time-out.
        process = subprocess.Popen(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", PARAVIEW,
                                    "--dr", "--script=" + session], env=environment,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                   start_new_session=True)
        try:
            output, _ = process.communicate(timeout=240)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            output, _ = process.communicate()
            self.fail("the ParaView client did not finish within 240 s:\n" + output[-2000:])
        run = subprocess.CompletedProcess(process.args, process.returncode, output, "")
        self.assertTrue(os.path.exists(result_path), run.stdout + run.stderr)
        with open(result_path) as handle:
            result = json.load(handle)
        shutil.rmtree(folder)
        self.assertEqual(result["errors"], [])
        self.assertEqual(result["counts"], [6, 4, 29])
        self.assertEqual(result["lines"], 5)
        self.assertEqual(result["labels"], [1, 0, 0, 0, 0, 0])  # the head's twitch
        self.assertEqual(result["menu"], "Temporal")
        self.assertEqual(result["groups"], ["Detection", "Correction", "Data"])
        width, height, colours = png_pixels(SCREENSHOT)
        self.assertEqual((width, height), (900, 600))
        self.assertGreater(len(colours), 3, "the screenshot is blank")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
