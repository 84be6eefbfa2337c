# SPDX-License-Identifier: BSD-3-Clause
"""The pictures script (Utilities/make_pictures.py) under pvpython in Xvfb: it writes the
line chart, the 3D view and the speed percentiles chart as PNGs of the documented sizes,
not blank, with the red of the marked (corrected) input samples in the chart, the twitch
colour of the corrected head in the 3D view, the red of the maximum speeds and the blue of
the corrected trajectory in ParaView's Plot Selection Over Time; a joint the recording does
not have is an error naming the joints.

    python3 test_pictures.py PVPYTHON SCRIPT PLUGIN OUT_DIR
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_images import png_pixels  # noqa: E402

PVPYTHON, SCRIPT, PLUGIN, OUT = sys.argv[1:5]
shutil.rmtree(OUT, ignore_errors=True)
failures = []


def run(*arguments):
    return subprocess.run(["xvfb-run", "-a", PVPYTHON, SCRIPT, "--plugin", PLUGIN] +
                          list(arguments), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=300)


def near(colours, rgb, tolerance=40):
    return any(all(abs(c[i] - rgb[i]) <= tolerance for i in range(3)) for c in colours)


result = run("--out", OUT)
if result.returncode != 0:
    sys.exit("make_pictures.py failed:\n" + result.stdout)
for name, size, colour, what in (
        ("trajectory.png", (1000, 420), (214, 56, 0), "the marked samples' red"),
        ("skeleton.png", (700, 600), (214, 56, 0), "the twitch colour of the head"),
        ("speed-percentiles.png", (1000, 460), (214, 56, 0), "the maximum speeds' red"),
        ("before-after.png", (1000, 420), (0, 115, 179), "the corrected trajectory's blue")):
    path = os.path.join(OUT, name)
    if not os.path.exists(path):
        failures.append("%s was not written" % name)
        continue
    width, height, colours = png_pixels(path)
    if (width, height) != size:
        failures.append("%s is %dx%d, expected %dx%d" % ((name, width, height) + size))
    if len(colours) < 10:
        failures.append("%s is blank" % name)
    if not near(colours, colour):
        failures.append("%s does not show %s" % (name, what))

result = run("--out", OUT, "--joint", "Tail")
if result.returncode == 0 or "no joint Tail" not in result.stdout or "Head" not in result.stdout:
    failures.append("an unknown joint is not reported:\n" + result.stdout[-1000:])

if failures:
    sys.exit("\n".join(failures))
print("pictures written and checked in", OUT)
