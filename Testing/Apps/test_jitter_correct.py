#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""jitter-correct as a shell user runs it: the golden cases through the tool (output table
within 1e-9 m, summary line with the reference counts), and every failure an 'error:'
line, a non-zero exit and no output file left behind.

    python3 test_jitter_correct.py TOOL GOLDEN_DIR
"""
import ast
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

TOOL, GOLDEN = sys.argv[1], sys.argv[2]
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")
UNITS = {"poses": "poses", "s": "s", "ms": "ms"}


def read_table(path):
    with open(path, newline="") as handle:
        text = handle.read()
    delimiter = "\t" if "\t" in text else ","
    rows = [r for r in csv.reader(text.splitlines(), delimiter=delimiter) if r]
    start = next(i for i, r in enumerate(rows) if r[0] == "Timestamp")
    return rows[start], [[float(v) for v in r] for r in rows[start + 1:]]


def run(*arguments):
    return subprocess.run([TOOL, *arguments], capture_output=True, text=True, timeout=300)


class GoldenThroughTheTool(unittest.TestCase):
    def test_every_case(self):
        cases = []
        for name in ("cases.json", "cases-interp1d.json"):
            with open(os.path.join(GOLDEN, name)) as handle:
                cases += json.load(handle)
        self.assertGreaterEqual(len(cases), 36)
        folder = tempfile.mkdtemp(prefix="jitter-cli-")
        try:
            for case in cases:
                with self.subTest(case=case["expected"]):
                    output = os.path.join(folder, "out.tsv")
                    result = run(os.path.join(GOLDEN, case["input"]), output,
                                 "--threshold", repr(case["velocity_threshold"]),
                                 "--window", repr(case["window"]),
                                 "--window-unit", UNITS[case["window_unit"]],
                                 "--method", case["method"])
                    self.assertEqual(result.returncode, 0, result.stderr)
                    self.assertEqual(result.stdout,
                                     "jumps=%d twitches=%d corrected_points=%d poses=%d joints=%d\n"
                                     % (case["jumps"], case["twitches"], case["corrected_points"],
                                        case["poses"], case["joints"]))
                    header, got = read_table(output)
                    e_header, expected = read_table(os.path.join(GOLDEN, case["expected"]))
                    self.assertEqual(header, e_header)
                    self.assertEqual(len(got), len(expected))
                    worst = max(abs(a - b) for r, e in zip(got, expected) for a, b in zip(r, e))
                    self.assertLessEqual(worst, 1e-9)
        finally:
            shutil.rmtree(folder)


class PerJoint(unittest.TestCase):
    """--joints, --joint-threshold, --joint-window and --joint-parameters: each joint is the
    reference's output for its own parameters, composed from the golden cases."""

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-joints-")
        with open(os.path.join(GOLDEN, "cases.json")) as handle:
            self.cases = [c for c in json.load(handle) if c["input"] == "steady30.tsv"
                          and c["method"] == "default" and c["window_unit"] == "poses"]
        self.input = os.path.join(GOLDEN, "steady30.tsv")
        self.header, self.rows = read_table(self.input)
        self.joints = [name[:-2] for name in self.header[1::3]]

    def tearDown(self):
        shutil.rmtree(self.folder)

    def output(self, *options):
        target = os.path.join(self.folder, "out.tsv")
        result = run(self.input, target, "--threshold", "9", "--window", "7", *options)
        self.assertEqual(result.returncode, 0, result.stderr)
        return read_table(target)[1]

    def assertComposed(self, rows):
        """Joint j as golden case j % 3 corrects it."""
        expected = [read_table(os.path.join(GOLDEN, c["expected"]))[1] for c in self.cases]
        for j in range(len(self.joints)):
            want = expected[j % len(self.cases)]
            worst = max(abs(row[1 + 3 * j + a] - w[1 + 3 * j + a])
                        for row, w in zip(rows, want) for a in range(3))
            self.assertLessEqual(worst, 1e-9, self.joints[j])

    def test_options_give_each_joint_its_case(self):
        self.assertGreaterEqual(len(self.cases), 3)
        options = []
        for j, joint in enumerate(self.joints):
            case = self.cases[j % len(self.cases)]
            options += ["--joint-threshold", "%s=%r" % (joint, case["velocity_threshold"]),
                        "--joint-window", "%s=%d" % (joint.lower(), case["window"])]
        self.assertComposed(self.output(*options))

    def test_a_parameters_file_gives_each_joint_its_case(self):
        path = os.path.join(self.folder, "joints.csv")
        with open(path, "w") as handle:
            handle.write("Window,Joint,VelocityThreshold\n")
            for j, joint in enumerate(self.joints):
                case = self.cases[j % len(self.cases)]
                handle.write("%d,%s,%r\n" % (case["window"], joint, case["velocity_threshold"]))
        self.assertComposed(self.output("--joint-parameters", path))
        # An option after the file wins over it.
        case = self.cases[0]
        rows = self.output("--joint-parameters", path, "--joint-threshold",
                           "%s=%r" % (self.joints[1], case["velocity_threshold"]),
                           "--joint-window", "%s=%d" % (self.joints[1], case["window"]))
        _, want = read_table(os.path.join(GOLDEN, case["expected"]))
        self.assertLessEqual(max(abs(r[4 + a] - w[4 + a]) for r, w in zip(rows, want)
                                 for a in range(3)), 1e-9)

    def test_only_the_joints_chosen_are_corrected(self):
        case = self.cases[0]
        plain = os.path.join(self.folder, "plain.tsv")
        run(self.input, plain, "--threshold", repr(case["velocity_threshold"]),
            "--window", str(case["window"]))
        _, everything = read_table(plain)
        target = os.path.join(self.folder, "some.tsv")
        result = run(self.input, target, "--threshold", repr(case["velocity_threshold"]),
                     "--window", str(case["window"]), "--joints", "Head,handleft")
        self.assertEqual(result.returncode, 0, result.stderr)
        _, rows = read_table(target)
        for j, joint in enumerate(self.joints):
            source = everything if joint in ("Head", "HandLeft") else self.rows
            for row, want in zip(rows, source):
                self.assertEqual(row[1 + 3 * j:4 + 3 * j], want[1 + 3 * j:4 + 3 * j], joint)

    def test_bad_joints_and_values_are_errors_and_nothing_is_written(self):
        target = os.path.join(self.folder, "out.tsv")
        bad_file = os.path.join(self.folder, "bad.tsv")
        with open(bad_file, "w") as handle:
            handle.write("Joint\tVelocityThreshold\nHead\t2\nNeck\tfast\n")
        for options, code, error in (
                (["--joints", "Head,Tail"], 1, "Joint selection or parameters: no joint named "
                 "'Tail' in the input (its joints: Head, Neck, HandLeft, HandRight, FootLeft)"),
                (["--joint-threshold", "Wing=2"], 1, "no joint named 'Wing' in the input"),
                (["--joint-threshold", "Head=-1"], 1, "joint 'Head': VelocityThreshold must be "
                 "a finite number of m/s greater than 0, got -1"),
                (["--joint-window", "Head=2.5"], 1, "joint 'Head': Window"),
                (["--joint-parameters", bad_file], 1,
                 bad_file + ": line 3: VelocityThreshold of 'Neck': 'fast' is not a number"),
                (["--joint-threshold", "Head"], 2, "--joint-threshold expects NAME=VALUE with "
                 "VALUE a number, got 'Head'"),
                (["--joints", "Head,,Neck"], 2, "--joints expects joint names separated by "
                 "commas, got 'Head,,Neck'")):
            with self.subTest(options=options):
                result = run(self.input, target, *options)
                self.assertEqual(result.returncode, code, result.stderr)
                self.assertIn(error, result.stderr)
                self.assertFalse(os.path.exists(target))


class SpeedPercentiles(unittest.TestCase):
    """--speed-percentiles: each joint's input speeds against NumPy's percentiles of the
    sample (sample_recording_speeds.tsv, made by make_speed_percentiles.py), and the file
    as a --joint-parameters file."""

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-speeds-")
        self.sample = os.path.join(DATA, "sample_recording.tsv")
        self.expected = self.table(os.path.join(DATA, "sample_recording_speeds.tsv"))

    def tearDown(self):
        shutil.rmtree(self.folder)

    @staticmethod
    def table(path_or_text, text=False):
        lines = (path_or_text if text else open(path_or_text).read()).splitlines()
        header = lines[0].split("\t")
        return [dict(zip(header, line.split("\t"))) for line in lines[1:]]

    def test_each_joint_as_numpy_computes_it(self):
        speeds = os.path.join(self.folder, "speeds.tsv")
        result = run(self.sample, os.path.join(self.folder, "out.tsv"),
                     "--joint-threshold", "HandLeft=2", "--joints",
                     "Head,Neck,SpineBase,HandLeft,HandRight", "--speed-percentiles", speeds)
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = self.table(speeds)
        self.assertEqual([r["Joint"] for r in rows], [r["Joint"] for r in self.expected])
        for row, want in zip(rows, self.expected):
            for column in ("Percentile50", "Percentile90", "Percentile99", "Percentile99_9",
                           "Maximum"):
                self.assertEqual(float(row[column]), float(want[column]),
                                 (row["Joint"], column))
            self.assertEqual(row["MeasuredSteps"], want["MeasuredSteps"])
            self.assertEqual(row["Corrected"], "0" if row["Joint"] == "FootLeft" else "1")
            if row["Joint"] == "HandLeft":
                self.assertEqual(float(row["VelocityThreshold"]), 2.0)
                # Above 2 m/s: fewer than above 1, at least the artifacts' steps.
                self.assertLessEqual(int(row["StepsAboveThreshold"]),
                                     int(want["StepsAboveOne"]))
                self.assertGreater(int(row["StepsAboveThreshold"]), 0)
            else:
                self.assertEqual(float(row["VelocityThreshold"]), 1.0)
                self.assertEqual(row["StepsAboveThreshold"], want["StepsAboveOne"])

    def test_printed_and_fed_back_as_joint_parameters(self):
        result = run(self.sample, os.path.join(self.folder, "printed.tsv"),
                     "--speed-percentiles", "-")
        self.assertEqual(result.returncode, 0, result.stderr)
        header = "Joint\tCorrected\tMeasuredSteps"
        self.assertTrue(result.stdout.startswith(header), result.stdout[:200])
        text = result.stdout[:result.stdout.index("jumps=")]
        rows = self.table(text, text=True)
        self.assertEqual(len(rows), len(self.expected))
        # The user raises the hands' thresholds in the file and gives it back.
        lines = text.splitlines()
        column = lines[0].split("\t").index("VelocityThreshold")
        edited = [lines[0]]
        for line in lines[1:]:
            cells = line.split("\t")
            if cells[0].startswith("Hand"):
                cells[column] = "3.5"
            edited.append("\t".join(cells))
        parameters = os.path.join(self.folder, "parameters.tsv")
        with open(parameters, "w") as handle:
            handle.write("\n".join(edited) + "\n")
        from_file = os.path.join(self.folder, "from-file.tsv")
        from_options = os.path.join(self.folder, "from-options.tsv")
        self.assertEqual(run(self.sample, from_file, "--joint-parameters",
                             parameters).returncode, 0)
        self.assertEqual(run(self.sample, from_options, "--joint-threshold", "HandLeft=3.5",
                             "--joint-threshold", "HandRight=3.5").returncode, 0)
        with open(from_file, "rb") as a, open(from_options, "rb") as b, \
                open(os.path.join(self.folder, "printed.tsv"), "rb") as c:
            file_bytes, option_bytes, plain_bytes = a.read(), b.read(), c.read()
        self.assertEqual(file_bytes, option_bytes)
        self.assertNotEqual(file_bytes, plain_bytes)

    def test_an_unwritable_speed_file_leaves_nothing(self):
        output = os.path.join(self.folder, "out.tsv")
        result = run(self.sample, output, "--speed-percentiles",
                     os.path.join(self.folder, "no-such-folder", "speeds.tsv"))
        self.assertEqual(result.returncode, 1)
        self.assertIn("no-such-folder", result.stderr)
        self.assertEqual(os.listdir(self.folder), [])

    def test_an_unwritable_output_leaves_no_speed_file(self):
        result = run(self.sample, os.path.join(self.folder, "no-such-folder", "out.tsv"),
                     "--speed-percentiles", os.path.join(self.folder, "speeds.tsv"))
        self.assertEqual(result.returncode, 1)
        self.assertEqual(os.listdir(self.folder), [])

    def test_a_failed_correction_leaves_no_speed_file(self):
        speeds = os.path.join(self.folder, "speeds.tsv")
        result = run(self.sample, os.path.join(self.folder, "out.tsv"),
                     "--joint-threshold", "Tail=2", "--speed-percentiles", speeds)
        self.assertEqual(result.returncode, 1)
        self.assertIn("Tail", result.stderr)
        self.assertEqual(os.listdir(self.folder), [])


class Failures(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-cli-")
        self.input = os.path.join(GOLDEN, "steady30.tsv")
        self.output = os.path.join(self.folder, "out.tsv")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def assertFailed(self, result, code, message):
        self.assertEqual(result.returncode, code, result.stdout + result.stderr)
        self.assertEqual(result.stdout, "")
        self.assertTrue(result.stderr.startswith("error: "), result.stderr)
        self.assertIn(message, result.stderr)

    def test_malformed_input_names_file_and_line(self):
        bad = os.path.join(self.folder, "bad.tsv")
        with open(bad, "w") as handle:
            handle.write("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n0.5\t1\tnope\t3\n")
        self.assertFailed(run(bad, self.output), 1, bad + ": line 3: column 3 (A_Y): 'nope' is not a number")
        self.assertFalse(os.path.exists(self.output))

    def test_missing_input(self):
        self.assertFailed(run(os.path.join(self.folder, "none.tsv"), self.output), 1,
                          "none.tsv: cannot open: No such file or directory")
        self.assertFalse(os.path.exists(self.output))

    def test_invalid_parameters_leave_an_existing_output_alone(self):
        with open(self.output, "w") as handle:
            handle.write("keep me\n")
        self.assertFailed(run(self.input, self.output, "--threshold", "0"), 1, "VelocityThreshold")
        self.assertFailed(run(self.input, self.output, "--window", "-3"), 1, "Window")
        self.assertFailed(run(self.input, self.output, "--window", "2.5"), 1, "whole number of poses")
        with open(self.output) as handle:
            self.assertEqual(handle.read(), "keep me\n")
        self.assertEqual(sorted(os.listdir(self.folder)), ["out.tsv"])

    def test_a_single_pose_is_warned_once_and_its_parameters_still_checked(self):
        one = os.path.join(self.folder, "one.tsv")
        with open(one, "w") as handle:
            handle.write("Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\n")
        result = run(one, self.output)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stderr.count("single time step"), 1, result.stderr)
        self.assertFailed(run(one, os.path.join(self.folder, "two.tsv"), "--threshold", "-1"), 1,
                          "VelocityThreshold")

    def test_the_warnings_before_an_error_are_shown_with_it(self):
        # A Qualisys header that promises more frames than the file has, then a bad
        # parameter: the count warning may explain what follows, so it is not lost.
        qtm = os.path.join(self.folder, "short.tsv")
        with open(qtm, "w") as handle:
            handle.write("NO_OF_FRAMES\t5\nNO_OF_MARKERS\t1\nFREQUENCY\t100\nMARKER_NAMES\tA\n"
                         "1\t0\t1\t2\t3\n2\t0.01\t1\t2\t3\n")
        result = run(qtm, self.output, "--threshold", "-1")
        self.assertEqual(result.returncode, 1, result.stderr)
        lines = result.stderr.splitlines()
        self.assertTrue(lines[0].startswith("warning: ") and "NO_OF_FRAMES" in lines[0], lines)
        self.assertTrue(lines[-1].startswith("error: ") and "VelocityThreshold" in lines[-1], lines)
        self.assertEqual(run(qtm, self.output, "--threshold", "-1", "--quiet").stderr.count(
            "warning"), 0)

    def test_unwritable_output(self):
        target = os.path.join(self.folder, "missing", "out.tsv")
        self.assertFailed(run(self.input, target), 1, target + ": cannot create")
        self.assertFalse(os.path.exists(os.path.dirname(target)))

    def test_output_equal_to_input_is_refused(self):
        copy = os.path.join(self.folder, "take.tsv")
        shutil.copy(self.input, copy)
        with open(copy, "rb") as handle:
            before = handle.read()
        self.assertFailed(run(copy, copy), 1, "is the input file")
        with open(copy, "rb") as handle:
            self.assertEqual(handle.read(), before)

    def test_a_standard_output_that_cannot_be_written_is_an_error(self):
        # The summary printed into a full device: the run fails and says so, though the
        # output file was written whole before it (and stays: it is complete).
        with open("/dev/full", "w") as full:
            result = subprocess.run([TOOL, self.input, self.output], stdout=full,
                                    stderr=subprocess.PIPE, text=True, timeout=300)
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertEqual(result.stderr, "error: the standard output could not be written (the "
                                        "output file is complete)\n")
        expected = run(self.input, os.path.join(self.folder, "again.tsv"), "--quiet")
        self.assertEqual(expected.returncode, 0, expected.stderr)
        with open(self.output, "rb") as first, open(os.path.join(self.folder, "again.tsv"),
                                                     "rb") as second:
            self.assertEqual(first.read(), second.read())
        # Quiet, nothing is printed: nothing can fail to be.
        with open("/dev/full", "w") as full:
            quiet = subprocess.run([TOOL, self.input, self.output, "--quiet"], stdout=full,
                                   stderr=subprocess.PIPE, text=True, timeout=300)
        self.assertEqual((quiet.returncode, quiet.stderr), (0, ""))

    def test_the_summary_reaches_a_pipe_whole(self):
        # Printed, then the process ends at once: what was printed is all there.
        reader = subprocess.Popen([TOOL, self.input, self.output], stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE)
        out, err = reader.communicate(timeout=300)
        self.assertEqual(reader.returncode, 0, err)
        self.assertRegex(out.decode(), r"^jumps=\d+ twitches=\d+ corrected_points=\d+ poses=\d+ "
                                       r"joints=\d+\n$")

    def test_command_line_errors_exit_2(self):
        self.assertFailed(run(self.input), 2, "expected INPUT and OUTPUT")
        self.assertFailed(run(self.input, self.output, "--threshold"), 2, "--threshold needs a value")
        self.assertFailed(run(self.input, self.output, "--threshold", "fast"), 2,
                          "--threshold expects a number, got 'fast'")
        self.assertFailed(run(self.input, self.output, "--window-unit", "hours"), 2,
                          "--window-unit expects poses|s|ms, got 'hours'")
        self.assertFailed(run(self.input, self.output, "--frobnicate"), 2, "unknown option '--frobnicate'")
        self.assertFalse(os.path.exists(self.output))


class Formats(unittest.TestCase):
    """The project's sample take in its four formats: a wide table in metres (dropout as
    nan), a Qualisys export in mm (dropout as zeros), a TRC file in mm (dropout as empty
    cells) and a C3D in steps of 0.1 mm (dropout as invalid samples) give the same
    corrections."""

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-cli-")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def correct(self, name, *options):
        output = os.path.join(self.folder, name + ".out.tsv")
        result = run(os.path.join(DATA, name), output, *options)
        self.assertEqual(result.returncode, 0, result.stderr)
        return result.stdout, read_table(output), output

    def test_same_corrections_in_every_format(self):
        wide_summary, (wide_header, wide_rows), _ = self.correct("sample_recording.tsv")
        self.assertRegex(wide_summary, r"^jumps=\d+ twitches=\d+ corrected_points=\d+ poses=300 joints=6\n$")
        # The exports round to 1 micrometre, the C3D to steps of 0.1 mm: the corrections
        # agree to that.
        for name, options, rounding in (("sample_recording_qtm.tsv", ["--zeros-missing"], 2e-3),
                                        ("sample_recording.trc", [], 2e-3),
                                        ("sample_recording.c3d", [], 0.06)):
            with self.subTest(name=name):
                summary, (header, rows), output = self.correct(name, *options)
                self.assertEqual(summary, wide_summary)
                self.assertEqual(header, wide_header)
                with open(output) as handle:
                    self.assertIn("LengthUnit\tmm\n", handle.read())
                worst = 0.0
                for row, wide in zip(rows, wide_rows):
                    self.assertAlmostEqual(row[0], wide[0], places=4)
                    for mm, m in zip(row[1:], wide[1:]):
                        if m != m:  # the dropout: nan in the table, zeros or nan here
                            self.assertTrue(mm != mm or mm == 0.0)
                            continue
                        worst = max(worst, abs(mm - 1000.0 * m))
                self.assertLess(worst, rounding)

    def test_qualisys_zeros_are_data_unless_asked(self):
        with_zeros, _, _ = self.correct("sample_recording_qtm.tsv")
        as_missing, _, _ = self.correct("sample_recording_qtm.tsv", "--zeros-missing")
        self.assertNotEqual(with_zeros, as_missing)


class C3d(unittest.TestCase):
    """A C3D in, a C3D out: the source with only the corrected samples changed."""

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-c3d-")
        self.sample = os.path.join(DATA, "sample_recording.c3d")
        with open(self.sample, "rb") as handle:
            self.original = handle.read()

    def tearDown(self):
        shutil.rmtree(self.folder)

    def path(self, name):
        return os.path.join(self.folder, name)

    def as_table(self, c3d):
        """The samples of a C3D as the tool reads them, through a correction that changes
        nothing."""
        table = self.path(os.path.basename(c3d) + ".tsv")
        result = run(c3d, table, "--threshold", "1e9", "--quiet")
        self.assertEqual(result.returncode, 0, result.stderr)
        return read_table(table)

    def test_nothing_corrected_is_the_same_file(self):
        result = run(self.sample, self.path("same.c3d"), "--threshold", "1000")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout, "jumps=0 twitches=0 corrected_points=0 poses=300 joints=6\n")
        with open(self.path("same.c3d"), "rb") as handle:
            self.assertEqual(handle.read(), self.original)

    def test_only_the_corrected_samples_change(self):
        corrected = self.path("corrected.c3d")
        result = run(self.sample, corrected)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout, "jumps=6 twitches=4 corrected_points=29 poses=300 joints=6\n")
        with open(corrected, "rb") as handle:
            written = handle.read()
        self.assertEqual(len(written), len(self.original))
        self.assertEqual(written[:1024], self.original[:1024])  # header and parameters
        frame = (4 * 6 + 2 * 4) * 2  # 6 points, 2 analog channels x 4 samples, 16-bit words
        changed_points = set()
        for f in range(300):
            at = 1024 + f * frame
            self.assertEqual(written[at + 48:at + frame], self.original[at + 48:at + frame])
            for p in range(6):
                point = slice(at + 8 * p, at + 8 * p + 8)
                if written[point] != self.original[point]:
                    changed_points.add((f, p))
                    self.assertEqual(written[at + 8 * p + 6:at + 8 * p + 8], b"\0\0")  # processed
        self.assertGreater(len(changed_points), 0)
        self.assertLessEqual(len(changed_points), 29)
        # Each changed sample is the corrected value to the nearest 0.1 mm step.
        direct = self.path("direct.tsv")
        self.assertEqual(run(self.sample, direct).returncode, 0)
        _, want = read_table(direct)
        _, got = self.as_table(corrected)
        for f, p in changed_points:
            for a in range(3):
                self.assertAlmostEqual(got[f][1 + 3 * p + a], want[f][1 + 3 * p + a], delta=0.0501)

    def test_a_table_becomes_a_new_c3d(self):
        new = self.path("new.c3d")
        result = run(os.path.join(DATA, "sample_recording.tsv"), new)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(new, "rb") as handle:
            self.assertEqual(handle.read(2), b"\x02\x50")
        table = self.path("corrected.tsv")
        run(os.path.join(DATA, "sample_recording.tsv"), table)
        header, want = read_table(table)
        new_header, got = self.as_table(new)
        self.assertEqual(new_header, header)
        for row, expected in zip(got, want):
            self.assertAlmostEqual(row[0], expected[0], places=12)
            for value, wanted in zip(row[1:], expected[1:]):
                if wanted != wanted:
                    self.assertTrue(value != value)
                else:
                    self.assertAlmostEqual(value, wanted, delta=2e-7 * max(1.0, abs(wanted)))

    def test_a_variable_frame_rate_cannot_be_a_c3d(self):
        target = self.path("variable.c3d")
        result = run(os.path.join(GOLDEN, "variable15.tsv"), target)
        self.assertEqual(result.returncode, 1)
        self.assertIn(target + ": the timestamps are not at one frame rate, as C3D keeps them "
                      "(POINT:RATE)", result.stderr)
        self.assertFalse(os.path.exists(target))


class TimeUnits(unittest.TestCase):
    """Timestamps in milliseconds, as the reference toolbox reads them: auto detection,
    --time-unit, and the output in the file's own unit."""

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-cli-")
        times = [0, 33, 67, 100, 133, 167, 200, 233]
        lines = ["Timestamp\tA_X\tA_Y\tA_Z"]
        for p, t in enumerate(times):
            lines.append("%d\t%s\t0\t0" % (t, "1" if p == 3 else "0"))
        self.text = "\n".join(lines) + "\n"
        self.input = os.path.join(self.folder, "ms.tsv")
        with open(self.input, "w") as handle:
            handle.write(self.text)
        self.output = os.path.join(self.folder, "out.tsv")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def test_auto_reads_milliseconds_and_writes_them_back(self):
        # 1 m in 33 ms is 30 m/s: a twitch, put back on the line.
        for option in ([], ["--time-unit", "auto"], ["--time-unit", "ms"]):
            result = run(self.input, self.output, *option)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertTrue(result.stdout.startswith("jumps=0 twitches=1 corrected_points=1 "),
                            result.stdout)
            with open(self.output) as handle:
                written = handle.read()
            # The timestamps as they were; the record of the correction before the header.
            self.assertEqual(written[written.index("Timestamp"):],
                             self.text.replace("100\t1\t", "100\t0\t"))
            self.assertTrue(written.startswith("processing_steps\t[{'processing_type': "
                                               "'correct_jitter', "), written)

    def test_seconds_when_asked(self):
        # 1 m in 33 s is slow: nothing to correct.
        result = run(self.input, self.output, "--time-unit", "s")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(result.stdout.startswith("jumps=0 twitches=0 corrected_points=0 "),
                        result.stdout)

    def test_unknown_unit(self):
        result = run(self.input, self.output, "--time-unit", "h")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--time-unit expects auto|s|ms|us|100ns, got 'h'", result.stderr)
        self.assertFalse(os.path.exists(self.output))


def metadata_of(path):
    """The metadata lines of a table as the reference toolbox reads them: key, then the rest
    of the line, each value through ast.literal_eval when it is a Python literal."""
    separator = "," if path.endswith(".csv") else "\t"
    metadata = {}
    with open(path) as handle:
        for line in handle:
            key, _, value = line.rstrip("\n").partition(separator)
            if key == "Timestamp":
                break
            try:
                metadata[key] = ast.literal_eval(value)
            except (ValueError, SyntaxError):
                metadata[key] = value
    return metadata


class Metadata(unittest.TestCase):
    """Every metadata line survives a correction, in order, and the correction is recorded
    in processing_steps as the reference toolbox's own correct_jitter() records it."""

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-cli-")
        with open(os.path.join(GOLDEN, "steady30.tsv")) as handle:
            table = handle.read()
        self.input = os.path.join(self.folder, "in.tsv")
        with open(self.input, "w") as handle:
            handle.write("Subject\tanna\nDate recording\t2024-03-01 10:15:00.000\n"
                         "processing_steps\t[{'processing_type': 'trim', 'start': 0.5}]\n"
                         "system\tkinect\n" + table)

    def tearDown(self):
        shutil.rmtree(self.folder)

    def test_kept_in_order_and_the_correction_appended(self):
        first = os.path.join(self.folder, "once.tsv")
        result = run(self.input, first, "--threshold", "2", "--window", "250",
                     "--window-unit", "ms", "--method", "interp1d_nearest-up", "--no-jumps")
        self.assertEqual(result.returncode, 0, result.stderr)
        metadata = metadata_of(first)
        self.assertEqual(list(metadata), ["Subject", "Date recording", "processing_steps",
                                          "system"])
        self.assertEqual(metadata["Subject"], "anna")
        self.assertEqual(metadata["Date recording"], "2024-03-01 10:15:00.000")
        self.assertEqual(metadata["system"], "kinect")
        self.assertEqual(metadata["processing_steps"], [
            {"processing_type": "trim", "start": 0.5},
            {"processing_type": "correct_jitter", "velocity_threshold": 2.0, "window": 0.25,
             "window_unit": "s", "method": "interp1d_nearest-up", "correct_twitches": True,
             "correct_jumps": False}])

        # Corrected again, into a comma-separated table: a second entry.
        second = os.path.join(self.folder, "twice.csv")
        result = run(first, second, "--window", "3")
        self.assertEqual(result.returncode, 0, result.stderr)
        steps = metadata_of(second)["processing_steps"]
        self.assertEqual(len(steps), 3)
        self.assertEqual(steps[2], {"processing_type": "correct_jitter",
                                    "velocity_threshold": 1.0, "window": 3,
                                    "window_unit": "poses", "method": "default",
                                    "correct_twitches": True, "correct_jumps": True})

    def test_a_table_without_a_history_gets_one(self):
        output = os.path.join(self.folder, "out.tsv")
        result = run(os.path.join(GOLDEN, "steady30.tsv"), output, "--method", "pchip")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(metadata_of(output), {"processing_steps": [
            {"processing_type": "correct_jitter", "velocity_threshold": 1.0, "window": 5,
             "window_unit": "poses", "method": "pchip", "correct_twitches": True,
             "correct_jumps": True}]})

    def test_a_history_that_is_not_a_list_is_kept_and_said(self):
        with open(self.input) as handle:
            text = handle.read().replace("[{'processing_type': 'trim', 'start': 0.5}]", "trimmed")
        with open(self.input, "w") as handle:
            handle.write(text)
        output = os.path.join(self.folder, "out.tsv")
        result = run(self.input, output)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("processing_steps is not a list: expected '[...]', found 'trimmed'",
                      result.stderr)
        self.assertEqual(metadata_of(output)["processing_steps"], "trimmed")


class Usage(unittest.TestCase):
    def test_help(self):
        result = run("--help")
        self.assertEqual(result.returncode, 0)
        for option in ("--threshold", "--window", "--window-unit", "--method", "--no-twitches",
                       "--no-jumps", "--length-unit", "--time-unit", "--quiet", "--progress"):
            self.assertIn(option, result.stdout)

    def test_quiet_and_csv(self):
        folder = tempfile.mkdtemp(prefix="jitter-cli-")
        try:
            output = os.path.join(folder, "out.csv")
            result = run(os.path.join(GOLDEN, "steady30.tsv"), output, "--quiet")
            self.assertEqual((result.returncode, result.stdout, result.stderr), (0, "", ""))
            with open(output) as handle:
                self.assertTrue(handle.readline().startswith("processing_steps,[{"))
                self.assertTrue(handle.readline().startswith("Timestamp,Head_X,Head_Y,Head_Z,"))
        finally:
            shutil.rmtree(folder)

    def test_disabled_corrections_and_length_unit(self):
        folder = tempfile.mkdtemp(prefix="jitter-cli-")
        try:
            output = os.path.join(folder, "out.tsv")
            source = os.path.join(GOLDEN, "steady30.tsv")
            result = run(source, output, "--no-jumps", "--no-twitches")
            self.assertEqual(result.stdout,
                             "jumps=0 twitches=0 corrected_points=0 poses=400 joints=5\n")
            # Unchanged apart from formatting: the same doubles as the input.
            self.assertEqual(read_table(output), read_table(source))
            # Read as centimetres, every movement is 100 times slower: nothing to correct.
            result = run(source, output, "--length-unit", "cm")
            self.assertEqual(result.stdout,
                             "jumps=0 twitches=0 corrected_points=0 poses=400 joints=5\n")
        finally:
            shutil.rmtree(folder)


def run_on_terminal(*arguments):
    """The tool with stderr on a pseudo-terminal (stdout a pipe): what a user at a shell
    sees on stderr, and the exit status."""
    import pty
    main, secondary = pty.openpty()
    try:
        process = subprocess.Popen([TOOL, *arguments], stdout=subprocess.PIPE,
                                   stderr=secondary, text=True)
        os.close(secondary)
        secondary = None
        seen = b""
        while True:
            try:
                chunk = os.read(main, 65536)
            except OSError:  # the terminal closed with the last writer
                break
            if not chunk:
                break
            seen += chunk
        output, _ = process.communicate(timeout=300)
        return process.returncode, output, seen.decode()
    finally:
        os.close(main)
        if secondary is not None:
            os.close(secondary)


class Progress(unittest.TestCase):
    """Progress on stderr: asked for with --progress (a line per tenth of each stage when
    stderr is not a terminal; one line rewritten in place on a terminal, wiped at the end),
    shown unasked on a terminal only once the work takes about a second, never with
    --quiet. Scripts reading stderr through a pipe see what they always saw."""

    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp(prefix="jitter-cli-")
        cls.source = os.path.join(GOLDEN, "steady30.tsv")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.folder)

    def test_asked_for_through_a_pipe_a_line_per_tenth(self):
        output = os.path.join(self.folder, "piped.tsv")
        result = run(self.source, output, "--progress")
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = result.stderr.splitlines()
        stages = []
        for line in lines:
            stage, _, percent = line.rpartition(": ")
            self.assertRegex(percent, r"^(0|[1-9]0|100)%$", line)
            if not stages or stages[-1] != stage:
                stages.append(stage)
        self.assertEqual(stages, ["Reading steady30.tsv", "Correcting jitter",
                                  "Writing piped.tsv"])
        for stage in stages:
            percents = [int(l.rpartition(": ")[2][:-1]) for l in lines
                        if l.rpartition(": ")[0] == stage]
            self.assertEqual(percents, sorted(set(percents)), stage)
            self.assertEqual(percents[-1], 100, stage)
        # The summary on stdout, as without progress.
        self.assertEqual(result.stdout, run(self.source, output).stdout)

    def test_not_asked_for_a_pipe_sees_nothing_new(self):
        result = run(self.source, os.path.join(self.folder, "plain.tsv"))
        self.assertEqual((result.returncode, result.stderr), (0, ""))

    def test_on_a_terminal_one_line_rewritten_then_wiped(self):
        output = os.path.join(self.folder, "terminal.tsv")
        code, stdout, seen = run_on_terminal(self.source, output, "--progress")
        self.assertEqual(code, 0, seen)
        self.assertNotIn("\n", seen.replace("\r\n", "\n").rstrip("\n"))
        updates = [u for u in seen.split("\r") if u]
        self.assertTrue(all(u.endswith("%\x1b[K") for u in updates[:-1]), updates)
        self.assertEqual(updates[-1], "\x1b[K")  # the line wiped at the end
        self.assertIn("Correcting jitter 100%\x1b[K", updates)
        self.assertTrue(stdout.startswith("jumps="))

    def test_on_a_terminal_a_short_job_shows_nothing_unasked(self):
        code, _, seen = run_on_terminal(self.source, os.path.join(self.folder, "short.tsv"))
        self.assertEqual((code, seen), (0, ""))

    def test_quiet_wins(self):
        code, stdout, seen = run_on_terminal(self.source, os.path.join(self.folder, "q.tsv"),
                                             "--progress", "--quiet")
        self.assertEqual((code, stdout, seen), (0, "", ""))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
