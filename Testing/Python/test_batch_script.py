# SPDX-License-Identifier: BSD-3-Clause
"""The folder batch script under pvbatch: alone, with its files spread over 2 and 3
processes (--symmetric), and with each file split over 2 processes. A folder of good
recordings in every format, a malformed one and a file that is not a table:

- every good recording is written, the same bytes in every run, and matches the reference
  correction (golden inputs) or jitter-correct's (the sample in other formats);
- the malformed file is reported with its file and line, skipped and not written;
- each file gets a progress line, the summary table lists every file and the totals;
- the exit status is 1 (one file failed); the inputs are left exactly as they were;
- usage errors (same folder for input and output, a bad option) exit with 2.

    python3 test_batch_script.py MPIRUN PVBATCH BATCH_SCRIPT JITTER_CORRECT DATA GOLDEN WORK
"""
import hashlib
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from jitter_test_support import read_table  # noqa: E402

MPIRUN, PVBATCH, SCRIPT, TOOL, DATA, GOLDEN, WORK = sys.argv[1:8]
MPI = [MPIRUN, "--allow-run-as-root", "--oversubscribe"]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def digest(folder):
    """Every file's hash, by its path under `folder` (folders of frames included)."""
    hashes = {}
    for top, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(top, name)
            hashes[os.path.relpath(path, folder)] = hashlib.sha256(
                open(path, "rb").read()).hexdigest()
    return hashes


def run(command):
    return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=600)


shutil.rmtree(WORK, ignore_errors=True)
inputs = os.path.join(WORK, "recordings")
os.makedirs(inputs)
shutil.copy(os.path.join(GOLDEN, "steady30.tsv"), os.path.join(inputs, "steady30.tsv"))
shutil.copy(os.path.join(GOLDEN, "variable15.tsv"), os.path.join(inputs, "variable15.tsv"))
with open(os.path.join(DATA, "sample_recording.tsv")) as tabs, \
        open(os.path.join(inputs, "walk_comma.csv"), "w") as commas:
    commas.write(tabs.read().replace("\t", ","))
shutil.copy(os.path.join(DATA, "sample_recording.trc"), os.path.join(inputs, "walk.trc"))
shutil.copy(os.path.join(DATA, "sample_recording_qtm.tsv"), os.path.join(inputs, "walk_qtm.tsv"))
shutil.copy(os.path.join(DATA, "sample_recording.c3d"), os.path.join(inputs, "walk.c3d"))
# The toolbox's own formats and a folder of frames, made from the sample by jitter-correct
# with a threshold nothing reaches.
for made in ("walk.json", "walk.xlsx", "walk.mat", "walk_frames/frame_*.json"):
    if "/" in made:
        os.makedirs(os.path.join(inputs, os.path.dirname(made)))
    result = run([TOOL, os.path.join(DATA, "sample_recording.tsv"), os.path.join(inputs, made),
                  "--quiet", "--threshold", "1e9"])
    check(result.returncode == 0, "jitter-correct could not make %s: %s" % (made, result.stderr))
with open(os.path.join(inputs, "broken.tsv"), "w") as handle:
    handle.write("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n0.1\t1\t2\n")
with open(os.path.join(inputs, "notes.md"), "w") as handle:
    handle.write("not a recording\n")
before = digest(inputs)
good = ["steady30.tsv", "variable15.tsv", "walk.c3d", "walk.tsv", "walk_comma.csv",
        "walk_qtm.tsv", "walk.json", "walk.xlsx", "walk.mat", "walk_frames"]
options = ["--zeros-missing"]  # the Qualisys export marks untracked markers with zeros

runs = {
    "alone": [PVBATCH, SCRIPT],
    "files over 2 processes": MPI + ["-np", "2", PVBATCH, "--symmetric", SCRIPT],
    "files over 3 processes": MPI + ["-np", "3", PVBATCH, "--symmetric", SCRIPT],
    "joints over 2 processes": MPI + ["-np", "2", PVBATCH, SCRIPT],
}
written = {}
for label, command in runs.items():
    out = os.path.join(WORK, label.replace(" ", "_"))
    # Stage lines only past a minute: a file of a sanitized or loaded build may take the
    # default's two seconds; the stages themselves are checked with --stages-after 0 below.
    result = run(command + [inputs, out] + options + ["--stages-after", "60"])
    text = result.stdout
    check(result.returncode == 1, "%s: exit status %d, expected 1 (one file failed)\n%s%s"
          % (label, result.returncode, text, result.stderr))
    check(sorted(os.listdir(out)) == sorted(good),
          "%s: wrote %s, expected %s" % (label, sorted(os.listdir(out)), sorted(good)))
    check("broken.tsv: FAILED, skipped: " in text and "broken.tsv: line 3: expected 4 cells"
          in text, "%s: the malformed file is not reported with its line:\n%s" % (label, text))
    for name in good:
        check(sum(1 for line in text.splitlines() if "] %s -> " % name.replace(
            "walk.tsv", "walk.trc") in line) == 1, "%s: no single progress line for %s" % (
                label, name))
    check(sorted(os.listdir(os.path.join(out, "walk_frames"))) ==
          sorted("frame_%d.json" % i for i in range(300)),
          "%s: the frames are not written as frames of the same names" % label)
    check(re.search(r"^all files +10 of 11 +3200 ", text, re.M),
          "%s: summary does not count 10 of 11:\n%s" % (label, text))
    check("notes.md" not in text, "%s: a file that is not a table was taken" % label)
    check(not re.search(r"^\S.*:   (Reading|Correcting|Writing) ", text, re.M),
          "%s: stage lines before --stages-after:\n%s" % (label, text))
    written[label] = digest(out)
    check(digest(inputs) == before, "%s: the input folder was changed" % label)

reference_label = "alone"
for label, files in written.items():
    check(files == written[reference_label],
          "%s: outputs differ from the run alone" % label)

out = os.path.join(WORK, "alone")
# Golden input with the default options: the reference correction.
times, rows, _ = read_table(os.path.join(out, "steady30.tsv"))
_, want, _ = read_table(os.path.join(GOLDEN, "expected", "steady30_1_5_poses_default.tsv"))
worst = max(abs(a - b) for r, w in zip(rows, want) for a, b in zip(r, w))
check(len(rows) == len(want) and worst <= 1e-9, "steady30: differs from the reference by %g"
      % worst)
# Other formats: the same as jitter-correct on the same file with the same options.
for source, name in (("walk.trc", "walk.tsv"), ("walk_qtm.tsv", "walk_qtm.tsv"),
                     ("walk_comma.csv", "walk_comma.csv"), ("walk.c3d", "walk.c3d"),
                     ("walk.json", "walk.json"), ("walk.xlsx", "walk.xlsx"),
                     ("walk.mat", "walk.mat"),
                     ("walk_frames", "walk_frames/frame_100.json")):
    expected = os.path.join(WORK, "tool-" + name)
    if "/" in name:  # a folder of frames: compared by one of them
        os.makedirs(os.path.dirname(expected), exist_ok=True)
        result = run([TOOL, os.path.join(inputs, source),
                      os.path.join(os.path.dirname(expected), "frame_*.json"), "--quiet"]
                     + options)
    else:
        result = run([TOOL, os.path.join(inputs, source), expected, "--quiet"] + options)
    check(result.returncode == 0, "jitter-correct failed on %s: %s" % (source, result.stderr))
    check(open(expected, "rb").read() == open(os.path.join(out, name), "rb").read(),
          "%s: batch output differs from jitter-correct's" % name)

# Options reach the filter: a seconds window with cubic re-interpolation.
cubic = os.path.join(WORK, "cubic")
result = run([PVBATCH, SCRIPT, inputs, cubic, "--window", "0.25", "--window-unit", "s",
              "--method", "cubic"])
_, rows, _ = read_table(os.path.join(cubic, "steady30.tsv"))
_, want, _ = read_table(os.path.join(GOLDEN, "expected", "steady30_1_0p25_s_cubic.tsv"))
worst = max(abs(a - b) for r, w in zip(rows, want) for a, b in zip(r, w))
check(worst <= 1e-9, "cubic, 0.25 s: differs from the reference by %g" % worst)
# ... and the correction is recorded with them; the sample's own metadata line is kept.
with open(os.path.join(cubic, "steady30.tsv")) as handle:
    first = handle.readline()
check(first == "processing_steps\t[{'processing_type': 'correct_jitter', 'velocity_threshold': "
      "1.0, 'window': 0.25, 'window_unit': 's', 'method': 'cubic', 'correct_twitches': True, "
      "'correct_jumps': True}]\n", "cubic, 0.25 s: the correction is recorded as %r" % first)
with open(os.path.join(cubic, "walk_comma.csv")) as handle:
    lines = [handle.readline() for _ in range(3)]
check(lines[0] == "Subject,synthetic sample\n" and lines[1] == "LengthUnit,m\n" and
      lines[2].startswith("processing_steps,[{'processing_type': 'correct_jitter', "),
      "walk_comma.csv: the metadata lines are %r" % lines)

# The reference toolbox's interp1d spellings and their short forms.
for method, expected in (("interp1d_quadratic", "steady30_1p0_5_poses_interp1d_quadratic.tsv"),
                         ("nearest-up", "steady30_1p0_5_poses_interp1d_nearest-up.tsv")):
    folder = os.path.join(WORK, method)
    result = run([PVBATCH, SCRIPT, inputs, folder, "--method", method])
    _, rows, _ = read_table(os.path.join(folder, "steady30.tsv"))
    _, want, _ = read_table(os.path.join(GOLDEN, "expected", expected))
    worst = max(abs(a - b) for r, w in zip(rows, want) for a, b in zip(r, w))
    check(worst <= 1e-9, "%s: differs from the reference by %g" % (method, worst))

# Timestamps in milliseconds: the reader's unit is the batch script's --time-unit, as for
# jitter-correct; the output keeps the file's unit.
ms_inputs = os.path.join(WORK, "ms-inputs")
os.makedirs(ms_inputs, exist_ok=True)
with open(os.path.join(ms_inputs, "ms.tsv"), "w") as handle:
    handle.write("Timestamp\tA_X\tA_Y\tA_Z\n" + "".join(
        "%d\t%s\t0\t0\n" % (t, "1" if p == 3 else "0")
        for p, t in enumerate((0, 33, 67, 100, 133, 167, 200, 233))))
for unit in ("auto", "s"):
    folder = os.path.join(WORK, "ms-" + unit)
    result = run([PVBATCH, SCRIPT, ms_inputs, folder, "--time-unit", unit])
    check(result.returncode == 0, "--time-unit %s: exit %d, %s" % (unit, result.returncode,
                                                                    result.stderr))
    expected = os.path.join(WORK, "tool-ms-%s.tsv" % unit)
    result = run([TOOL, os.path.join(ms_inputs, "ms.tsv"), expected, "--quiet",
                  "--time-unit", unit])
    check(open(expected, "rb").read() == open(os.path.join(folder, "ms.tsv"), "rb").read(),
          "--time-unit %s: batch output differs from jitter-correct's" % unit)
check(open(os.path.join(WORK, "ms-auto", "ms.tsv")).read() !=
      open(os.path.join(WORK, "ms-s", "ms.tsv")).read(),
      "--time-unit s gives the same correction as milliseconds")

# Per joint: the same as jitter-correct with the same options, and a name of no joint of
# a file fails that file with the tool's message.
joint_inputs = os.path.join(WORK, "joint-inputs")
os.makedirs(joint_inputs)
shutil.copy(os.path.join(GOLDEN, "steady30.tsv"), os.path.join(joint_inputs, "steady30.tsv"))
joint_file = os.path.join(WORK, "joints.csv")
with open(joint_file, "w") as handle:
    handle.write("Joint,Window\nHead,3\n")
joint_options = ["--joints", "Head,handleft", "--joint-threshold", "HandLeft=2",
                 "--joint-parameters", joint_file]
folder = os.path.join(WORK, "per-joint")
result = run([PVBATCH, SCRIPT, joint_inputs, folder] + joint_options)
check(result.returncode == 0, "per joint: exit %d, %s%s" % (result.returncode, result.stdout,
                                                            result.stderr))
expected = os.path.join(WORK, "tool-per-joint.tsv")
result = run([TOOL, os.path.join(joint_inputs, "steady30.tsv"), expected, "--quiet"] +
             joint_options)
check(result.returncode == 0, "per joint: jitter-correct failed: %s" % result.stderr)
check(os.path.exists(os.path.join(folder, "steady30.tsv")) and
      open(expected, "rb").read() == open(os.path.join(folder, "steady30.tsv"), "rb").read(),
      "per joint: batch output differs from jitter-correct's")
result = run([PVBATCH, SCRIPT, joint_inputs, os.path.join(WORK, "no-tail"), "--joints", "Tail"])
check(result.returncode == 1 and "no joint named 'Tail' in the input (its joints: Head, Neck, "
      "HandLeft, HandRight, FootLeft)" in result.stdout,
      "unknown joint: exit %d, %s" % (result.returncode, result.stdout))

# The stages of a long file: shown once a file has taken --stages-after seconds; with 0,
# every file's, in order, each from its start, between the file's start and its line.
stages = os.path.join(WORK, "stages")
result = run([PVBATCH, SCRIPT, joint_inputs, stages, "--stages-after", "0"])
lines = [l for l in result.stdout.splitlines() if l.startswith("[1/1] steady30.tsv")]
shown = [re.match(r"\[1/1\] steady30.tsv:   (.*) (\d+)%$", l) for l in lines[:-1]]
check(result.returncode == 0 and lines and all(shown) and " -> " in lines[-1],
      "stages: exit %d, lines %s" % (result.returncode, lines))
if all(shown):
    order = []
    for m in shown:
        if not order or order[-1] != m.group(1):
            order.append(m.group(1))
    check(order == ["Reading steady30.tsv", "Correcting jitter", "Writing steady30.tsv"],
          "stages: in order %s" % order)
    for stage in order:
        percents = [int(m.group(2)) for m in shown if m.group(1) == stage]
        check(percents == sorted(set(percents)) and set(percents) <= {0, 25, 50, 75, 100} and
              percents[-1] == 100, "stages: %s went %s" % (stage, percents))

# A window of 0 (every artifact held), as jitter-correct takes it.
held = os.path.join(WORK, "held")
result = run([PVBATCH, SCRIPT, joint_inputs, held, "--window", "0"])
expected = os.path.join(WORK, "tool-held.tsv")
run([TOOL, os.path.join(joint_inputs, "steady30.tsv"), expected, "--quiet", "--window", "0"])
check(result.returncode == 0 and os.path.exists(expected) and
      open(expected, "rb").read() == open(os.path.join(held, "steady30.tsv"), "rb").read(),
      "--window 0: exit %d, %s" % (result.returncode, result.stderr))

# Warnings under the file's line, once, instead of VTK's raw log.
single = os.path.join(WORK, "single")
os.makedirs(single, exist_ok=True)
with open(os.path.join(single, "one.tsv"), "w") as handle:
    handle.write("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n")
result = run([PVBATCH, SCRIPT, single, os.path.join(WORK, "single-out")])
warned = [l for l in result.stdout.splitlines() if "warning:" in l]
check(result.returncode == 0 and len(warned) == 1 and
      warned[0].startswith("[1/1] one.tsv:   warning: The input has a single time step") and
      "WARN" not in result.stdout + result.stderr,
      "single pose: exit %d, warnings %s\n%s" % (result.returncode, warned, result.stderr))

# Usage errors.
result = run([PVBATCH, SCRIPT, inputs, inputs])
check(result.returncode == 2 and "must not be INPUT_DIR" in result.stderr,
      "same folder: exit %d, %s" % (result.returncode, result.stderr))
check(digest(inputs) == before, "same folder: the inputs were changed")
result = run([PVBATCH, SCRIPT, inputs, os.path.join(WORK, "x"), "--plugin",
              os.path.join(WORK, "no-such-plugin.so")])
check(result.returncode == 2 and "cannot load the plugin" in result.stderr and
      "Traceback" not in result.stderr, "bad plugin: exit %d, %s" % (result.returncode,
                                                                   result.stderr))
result = run([PVBATCH, SCRIPT, inputs, os.path.join(WORK, "x"), "--threshold", "-1"])
check(result.returncode == 2 and "--threshold" in result.stderr,
      "bad threshold: exit %d, %s" % (result.returncode, result.stderr))

if failures:
    sys.exit("\n".join(failures))
print("batch script: %d runs agree; reference and jitter-correct matched" % len(runs))
