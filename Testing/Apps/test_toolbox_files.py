#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The reference toolbox's own file formats, both ways, through jitter-correct:

- files written the way the toolbox writes them (json.dump of its to_json() layout, openpyxl
  workbooks as its write_xlsx() lays them out, scipy's savemat of its save_mat() struct, raw
  Kinect frames in UTF-16LE) read with exactly the values they hold;
- files jitter-correct writes (JSON, XLSX, MAT, a folder of JSON frames) read back the way the
  toolbox's loaders read them (json.loads, openpyxl, scipy.io.loadmat(simplify_cells=True),
  frames sorted by the index in their names) give the same poses, joints, timestamps and
  metadata, plus the correction's processing step.

The recordings are made here; the expected values are the ones written.

    python3 test_toolbox_files.py TOOL
"""
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

TOOL = sys.argv[1]
NO_CORRECTION = ["--threshold", "1e9"]  # nothing is corrected: the output is the input

try:
    import openpyxl
except ImportError:  # the dependencies script installs it; a missing one is a failure
    openpyxl = None
try:
    import numpy
    import scipy.io
except ImportError:
    scipy = None


def recording(poses=40, joints=("Head", "HandRight", "SpineMid"), missing=True, seed=3):
    rng = random.Random(seed)
    times = [p / 30 for p in range(poses)]
    values = [[[rng.uniform(-2, 2) for _ in range(3)] for _ in joints] for _ in range(poses)]
    if missing:
        values[5][1] = [None, None, None]
    return list(joints), times, values


def read_tsv(path):
    """Our TSV output: metadata lines, the header, rows; values as floats (nan kept)."""
    metadata = {}
    with open(path) as handle:
        lines = handle.read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("Timestamp"))
    for line in lines[:start]:
        key, value = line.split("\t", 1)
        metadata[key] = value
    header = lines[start].split("\t")
    rows = [[float(cell) for cell in line.split("\t")] for line in lines[start + 1:] if line]
    joints = [name[:-2] for name in header[1::3]]
    return metadata, joints, rows


def same(a, b):
    if a is None or (isinstance(a, float) and math.isnan(a)):
        return b is None or (isinstance(b, float) and math.isnan(b))
    return a == b


def run(*args):
    result = subprocess.run([TOOL, *args], capture_output=True, text=True)
    if result.returncode != 0:
        raise AssertionError(f"jitter-correct {' '.join(args)} failed: {result.stderr}")
    return result


def write_tsv(path, joints, times, values, metadata):
    with open(path, "w") as handle:
        for key, value in metadata.items():
            handle.write(f"{key}\t{value}\n")
        handle.write("\t".join(["Timestamp"] + [f"{j}_{a}" for j in joints for a in "XYZ"]) + "\n")
        for t, pose in zip(times, values):
            cells = [repr(t)] + ["nan" if v is None else repr(v) for joint in pose for v in joint]
            handle.write("\t".join(cells) + "\n")


class ToolboxFiles(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-toolbox-")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def path(self, name):
        return os.path.join(self.folder, name)

    def assertRowsAre(self, rows, joints, times, values):
        self.assertEqual(len(rows), len(times))
        for row, t, pose in zip(rows, times, values):
            self.assertEqual(row[0], t)
            flat = [v for joint in pose for v in joint]
            for got, wanted in zip(row[1:], flat):
                self.assertTrue(same(wanted, got), f"{got} != {wanted}")

    # --- files the toolbox writes, read here -------------------------------------------

    def test_toolbox_json_reads_with_its_values(self):
        joints, times, values = recording()
        data = {"name": "take 3", "processing_steps": [], "Subject": 30}
        data["Poses"] = [{"Bodies": [{"Joints": [
            {"JointType": j, "Position": {"X": xyz[0], "Y": xyz[1], "Z": xyz[2]}}
            for j, xyz in zip(joints, pose)]}], "Timestamp": t} for t, pose in zip(times, values)]
        data["Poses"][7]["Bodies"][0]["Joints"][0]["Position"]["X"] = float("nan")
        with open(self.path("take.json"), "w") as handle:
            json.dump(data, handle)  # NaN for the float nan, null for None, as the toolbox
        run(self.path("take.json"), self.path("out.tsv"), *NO_CORRECTION)
        metadata, read_joints, rows = read_tsv(self.path("out.tsv"))
        values[7][0][0] = None
        self.assertEqual(read_joints, joints)
        self.assertRowsAre(rows, joints, times, values)
        self.assertEqual(metadata["name"], "take 3")
        self.assertEqual(metadata["Subject"], "30")

    def test_kinect_frames_read_as_one_recording(self):
        joints = ["Head", "Neck"]
        start = 637641867152956553
        for i in range(12):
            frame = {"FrameID": 1000 + i, "SensorID": 0, "Timestamp": start + 333333 * i,
                     "Bodies": [{"TrackingId": 7, "Joints": [
                         {"JointType": j, "TrackingState": "Tracked",
                          "Position": {"X": i + k / 10, "Y": 0.5, "Z": 2.0},
                          "Orientation": {"X": 0, "Y": 0, "Z": 0, "W": 1}}
                         for k, j in enumerate(joints)]}]}
            text = json.dumps(frame, separators=(",", ":"))
            with open(self.path(f"frame_{i}.json"), "wb") as handle:
                handle.write(text.encode("utf-16-le"))  # as Kinect's exporter: no BOM
        os.mkdir(self.path("out"))
        run(self.folder, self.path("out/out.tsv"), *NO_CORRECTION)
        metadata, read_joints, rows = read_tsv(self.path("out/out.tsv"))
        self.assertEqual(read_joints, joints)
        self.assertEqual([row[0] for row in rows], [float(start + 333333 * i) for i in range(12)])
        self.assertEqual(rows[10][1:4], [10.0, 0.5, 2.0])
        self.assertEqual(metadata["FrameID"], "1000")
        self.assertIn("Date recording", metadata)

    def test_toolbox_xlsx_reads_with_its_values(self):
        self.assertIsNotNone(openpyxl, "python3-openpyxl is missing")
        joints, times, values = recording(missing=False)  # the toolbox cannot read gaps there
        book = openpyxl.Workbook()
        sheet = book.active
        sheet.title = "Sheet"
        sheet.append(["Timestamp"] + [f"{j}_{a}" for j in joints for a in "XYZ"])
        for t, pose in zip(times, values):
            sheet.append([t] + [v for joint in pose for v in joint])
        meta = book.create_sheet("Metadata")
        meta.append(["name", "take 4"])
        meta.append(["processing_steps", json.dumps([{"processing_type": "trim", "start": 0.5}])])
        meta.append(["markers", "A", "B"])
        book.save(self.path("take.xlsx"))
        run(self.path("take.xlsx"), self.path("out.tsv"), *NO_CORRECTION)
        metadata, read_joints, rows = read_tsv(self.path("out.tsv"))
        self.assertEqual(read_joints, joints)
        # openpyxl writes numbers with 17 significant digits at most: the values it wrote.
        written = openpyxl.load_workbook(self.path("take.xlsx")).worksheets[0]
        for r, row in enumerate(rows):
            for c, got in enumerate(row):
                self.assertEqual(got, float(written.cell(r + 2, c + 1).value))
        self.assertEqual(metadata["name"], "take 4")
        self.assertEqual(metadata["markers"], "['A', 'B']")
        self.assertTrue(metadata["processing_steps"].startswith(
            "[{'processing_type': 'trim', 'start': 0.5}, {'processing_type': 'correct_jitter'"))

    def test_toolbox_mat_reads_with_its_values(self):
        self.assertIsNotNone(scipy, "python3-scipy is missing")
        joints, times, values = recording()
        # save_mat(): to_json()'s metadata, Poses replaced by to_dict()'s columns, None as NaN.
        poses = {"Timestamp": times}
        for j, joint in enumerate(joints):
            for a, axis in enumerate("XYZ"):
                poses[f"{joint}_{axis}"] = [math.nan if pose[j][a] is None else pose[j][a]
                                            for pose in values]
        data = {"name": "take 6", "Subject": 30, "processing_steps": [
            {"processing_type": "trim", "start": 0.5, "end": math.nan}], "Poses": poses}
        scipy.io.savemat(self.path("take.mat"), {"data": data})
        run(self.path("take.mat"), self.path("out.tsv"), *NO_CORRECTION)
        metadata, read_joints, rows = read_tsv(self.path("out.tsv"))
        self.assertEqual(read_joints, joints)
        self.assertRowsAre(rows, joints, times, values)
        self.assertEqual(metadata["name"], "take 6")
        self.assertEqual(metadata["Subject"], "30")
        # NaN in a processing step is None, as the toolbox's loader makes it.
        self.assertTrue(metadata["processing_steps"].startswith(
            "[{'processing_type': 'trim', 'start': 0.5, 'end': None}, "))

    # --- files written here, read as the toolbox reads them -----------------------------

    def test_our_mat_reads_in_the_toolbox_as_written(self):
        self.assertIsNotNone(scipy, "python3-scipy is missing")
        joints, times, values = self.source()
        run(self.path("in.tsv"), self.path("out.mat"), *NO_CORRECTION)
        data = scipy.io.loadmat(self.path("out.mat"), simplify_cells=True)["data"]
        columns = data["Poses"]
        self.assertEqual(list(columns)[0], "Timestamp")
        poses = []
        for p in range(len(columns["Timestamp"])):
            poses.append((float(columns["Timestamp"][p]), {
                h[:-2]: tuple(float(columns[h[:-2] + a][p]) for a in ("_X", "_Y", "_Z"))
                for h in columns if h.endswith("_X")}))
        self.assertToolboxPoses(poses, joints, times, values)
        self.assertEqual(data["name"], "take 5")
        self.assertEqual(data["Subject"], "30")
        steps = data["processing_steps"]
        steps = [steps] if isinstance(steps, dict) else list(steps)  # loadmat squeezes one
        self.assertEqual(steps[0]["processing_type"], "correct_jitter")
        self.assertEqual(steps[0]["velocity_threshold"], 1e9)

    def test_matio_and_libzip_are_loaded_only_for_their_files(self):
        # The dynamic loader's own account of what it loads (glibc's LD_DEBUG=libs): matio
        # for MAT files, libzip (and OpenSSL's libcrypto with it) for XLSX ones.
        def loaded(*args):
            env = dict(os.environ, LD_DEBUG="libs")
            result = subprocess.run([TOOL, *args], capture_output=True, text=True, env=env)
            self.assertEqual(result.returncode, 0, result.stderr[-2000:])
            return {name for name in ("libmatio", "libzip", "libcrypto")
                    if name in result.stderr}
        self.source()
        self.assertEqual(loaded(self.path("in.tsv"), self.path("out.tsv"), *NO_CORRECTION), set())
        self.assertEqual(loaded(self.path("in.tsv"), self.path("out.json"), *NO_CORRECTION),
                         set())
        # matio's own dependencies bring libcrypto too.
        for args in (("in.tsv", "out.mat"), ("out.mat", "back.tsv")):
            libraries = loaded(*map(self.path, args), *NO_CORRECTION)
            self.assertIn("libmatio", libraries)
            self.assertNotIn("libzip", libraries)
        for args in (("in.tsv", "out.xlsx"), ("out.xlsx", "back2.tsv")):
            self.assertEqual(loaded(*map(self.path, args), *NO_CORRECTION),
                             {"libzip", "libcrypto"})
        def rows(name):
            with open(self.path(name)) as handle:
                text = handle.read()
            return text[text.index("Timestamp\t"):]
        self.assertEqual(rows("back.tsv"), rows("out.tsv"))
        self.assertEqual(rows("back2.tsv"), rows("out.tsv"))

    def source(self, missing=True):
        joints, times, values = recording(missing=missing)
        metadata = {"name": "take 5", "Subject": "'30'", "processing_steps": "[]"}
        write_tsv(self.path("in.tsv"), joints, times, values, metadata)
        return joints, times, values

    def assertToolboxPoses(self, poses, joints, times, values):
        """poses: [(timestamp, {joint: (x, y, z)})] as the toolbox's Pose objects hold them."""
        self.assertEqual(len(poses), len(times))
        for (t, got), wanted_t, pose in zip(poses, times, values):
            self.assertEqual(t, wanted_t)
            self.assertEqual(list(got), joints)
            for j, wanted in zip(joints, pose):
                for a, b in zip(got[j], wanted):
                    self.assertTrue(same(b, a), f"{a} != {b}")

    def test_our_json_reads_in_the_toolbox_as_written(self):
        joints, times, values = self.source()
        run(self.path("in.tsv"), self.path("out.json"), *NO_CORRECTION)
        with open(self.path("out.json"), "rb") as handle:
            data = json.loads(handle.read().decode("ascii"))  # json.dumps' ensure_ascii text
        metadata = {k: v for k, v in data.items() if k != "Poses"}
        poses = [(p["Timestamp"], {j["JointType"]: (j["Position"]["X"], j["Position"]["Y"],
                                                    j["Position"]["Z"])
                                   for j in p["Bodies"][0]["Joints"]}) for p in data["Poses"]]
        self.assertToolboxPoses(poses, joints, times, values)
        self.assertEqual(metadata["name"], "take 5")
        self.assertEqual(metadata["Subject"], "30")  # a str, as literal_eval gives it
        self.assertEqual([s["processing_type"] for s in metadata["processing_steps"]],
                         ["correct_jitter"])
        self.assertIs(metadata["processing_steps"][0]["correct_twitches"], True)

    def test_our_frames_read_in_the_toolbox_as_written(self):
        joints, times, values = self.source()
        run(self.path("in.tsv"), self.path("frames/"), *NO_CORRECTION)
        names = [n for n in os.listdir(self.path("frames")) if re.fullmatch(r".*_\d+\.json", n)]
        names.sort(key=lambda n: int(n.split(".")[0].split("_")[-1]))  # the toolbox's order
        poses, metadata = [], {}
        for i, name in enumerate(names):
            with open(self.path(os.path.join("frames", name))) as handle:
                frame = json.load(handle)
            if i == 0:
                metadata = {k: v for k, v in frame.items() if k not in ("Poses", "Bodies")}
            poses.append((frame["Timestamp"], {
                j["JointType"]: (j["Position"]["X"], j["Position"]["Y"], j["Position"]["Z"])
                for j in frame["Bodies"][0]["Joints"]}))
        self.assertToolboxPoses(poses, joints, times, values)
        self.assertEqual(metadata["name"], "take 5")

    def test_our_xlsx_reads_in_the_toolbox_as_written(self):
        self.assertIsNotNone(openpyxl, "python3-openpyxl is missing")
        joints, times, values = self.source()
        run(self.path("in.tsv"), self.path("out.xlsx"), *NO_CORRECTION)
        book = openpyxl.load_workbook(self.path("out.xlsx"))
        data, meta = book.worksheets[0], book.worksheets[1]
        header = [c.value for c in data[1]]
        table = [[c.value for c in row] for row in data.iter_rows(min_row=2)]
        poses = []
        for row in table:
            cells = dict(zip(header, row))
            poses.append((float(cells["Timestamp"]), {
                h[:-2]: tuple(float(cells[h[:-2] + a]) for a in ("_X", "_Y", "_Z"))
                for h in header if h.endswith("_X")}))
        self.assertToolboxPoses(poses, joints, times, values)
        metadata = {}
        for row in meta.iter_rows():
            cells = [c.value for c in row[1:] if c.value is not None]
            metadata[row[0].value] = cells[0] if len(cells) == 1 else cells
        self.assertEqual(metadata["name"], "take 5")
        self.assertEqual(metadata["Subject"], "30")
        steps = json.loads(metadata["processing_steps"])
        self.assertEqual(steps[0]["processing_type"], "correct_jitter")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
