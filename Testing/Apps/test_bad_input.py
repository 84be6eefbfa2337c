#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Bad input through jitter-correct, each with its exact outcome: the error names the file
and the line (or the parameter), the exit status is 1, no output file is left behind, and
the input file is untouched. Also the inputs that look odd but are fine.

    python3 test_bad_input.py TOOL
"""
import hashlib
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest

TOOL = sys.argv[1]
HEADER = b"Timestamp\tA_X\tA_Y\tA_Z\n"
GARBAGE = b"\x7fELF\x02\x01\x01\x00" + b"\xff" * 60
HUGE = b"1" * 10_000_000



def workbook(sheet):
    """An xlsx whose first sheet is `sheet` (bytes of its XML), laid out as openpyxl does."""
    import io
    import zipfile
    main = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
    parts = {
        "[Content_Types].xml": '<Types xmlns="http://schemas.openxmlformats.org/package/2006/'
                               'content-types"/>',
        "xl/workbook.xml": '<workbook xmlns="http://schemas.openxmlformats.org/spreadsheetml/'
                           '2006/main" xmlns:r="%s"><sheets><sheet name="Sheet" sheetId="1" '
                           'r:id="rId1"/></sheets></workbook>' % main,
        "xl/_rels/workbook.xml.rels": '<Relationships xmlns="http://schemas.openxmlformats.org/'
                                      'package/2006/relationships"><Relationship Id="rId1" '
                                      'Type="%s/worksheet" Target="worksheets/sheet1.xml"/>'
                                      '</Relationships>' % main,
        "xl/worksheets/sheet1.xml": sheet,
    }
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for name, text in parts.items():
            entry = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
            archive.writestr(entry, text, compress_type=zipfile.ZIP_DEFLATED)
    return out.getvalue()


SHEET = (b'<worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main"><sheetData>'
         b'<row r="1"><c r="A1" t="inlineStr"><is><t>Timestamp</t></is></c><c r="B1" t="inlineStr">'
         b'<is><t>A_X</t></is></c><c r="C1" t="inlineStr"><is><t>A_Y</t></is></c><c r="D1" '
         b't="inlineStr"><is><t>A_Z</t></is></c></row><row r="2"><c r="A2"><v>0</v></c><c r="B2">'
         b'<v>1</v></c><c r="C2"><f>B2*2</f></c><c r="D2"><v>3</v></c></row></sheetData></worksheet>')
# A MAT file whose `data` claims 2^40 doubles and holds 2.
HUGE_MAT = (b"MATLAB 5.0 MAT-file".ljust(116, b" ") + b"\0" * 8 + b"\x00\x01IM" +
            b"\x0e\0\0\0\x48\0\0\0" + b"\x06\0\0\0\x08\0\0\0\x06\0\0\0\0\0\0\0" +
            b"\x05\0\0\0\x08\0\0\0\0\0\x10\0\0\0\x10\0" + b"\x01\0\0\0\x04\0\0\0data\0\0\0\0" +
            b"\x09\0\0\0\x10\0\0\0" + b"\0" * 16)

# name: (content, expected error after "<path>: ")
BAD_FILES = {
    "empty.tsv": (b"", "the file is empty"),
    "blank.tsv": (b"\n\n  \n", "the file is empty"),
    "header_only.tsv": (HEADER, "line 1: the header is not followed by any data row"),
    "garbage.bin": (GARBAGE, "not a recording the reader knows (a table, a Qualisys TSV, a TRC, "
                              "a C3D, a JSON, an XLSX or a MAT file): it starts with binary data, "
                              "'\\x7fELF\\x02\\x01\\x01\\x00" + "\\xff" * 8 + "'"),
    "ragged.tsv": (HEADER + b"0\t1\t2\t3\n0.1\t1\t2\n",
                   "line 3: expected 4 cells (Timestamp and 3 per joint), found 3"),
    "too_wide.tsv": (HEADER + b"0\t1\t2\t3\t4\n",
                     "line 2: expected 4 cells (Timestamp and 3 per joint), found more (a separator at "
                     "the end of a line starts one more)"),
    "text_cell.tsv": (HEADER + b"0\t1\tleft\t3\n", "line 2: column 3 (A_Y): 'left' is not a number"),
    "inf_cell.tsv": (HEADER + b"0\t1\t2\t3\n0.1\tinf\t2\t3\n", "line 3: column 2 (A_X): 'inf' is infinite"),
    "same_time.tsv": (HEADER + b"0\t1\t2\t3\n0\t1\t2\t3\n",
                      "line 3: timestamps must increase strictly, but 0 follows 0"),
    "backwards.tsv": (HEADER + b"0.2\t1\t2\t3\n0.1\t1\t2\t3\n",
                      "line 3: timestamps must increase strictly, but 0.10000000000000001 follows "
                      "0.20000000000000001"),
    "nan_time.tsv": (HEADER + b"nan\t1\t2\t3\n", "line 2: column 1 (Timestamp): the timestamp is not a number"),
    "twice.tsv": (b"Timestamp\tA_X\tA_Y\tA_Z\tA_X\tA_Y\tA_Z\n0\t1\t2\t3\t4\t5\t6\n",
                  "line 1: joint 'A' appears twice in the header (column 5)"),
    "no_z.tsv": (b"Timestamp\tA_X\tA_Y\n0\t1\t2\n",
                 "line 1: joint 'A' has no Z column (expected 'A_Z' as column 4)"),
    "huge_line.tsv": (HEADER + b"0\t" + HUGE + b"\t2\t3\n",
                      "line 2: column 2 (A_X): '" + "1" * 40 + "...' is out of range"),
    "truncated.tsv": (HEADER + b"0\t1\t2\t3\n0.5\t1.2\t3.", "line 3: expected 4 cells (Timestamp and 3 per "
                                                          "joint), found 3"),
    "bad_unit.tsv": (b"LengthUnit\tinch\n" + HEADER + b"0\t1\t2\t3\n",
                     "line 1: unknown length unit 'inch' (expected m, cm or mm)"),
    "qtm_6d.tsv": (b"NO_OF_FRAMES\t1\nDATA_INCLUDED\t6D\n",
                   "line 2: DATA_INCLUDED is '6D'; only 3D marker data can be read"),
    "trc_units.trc": (b"PathFileType\t4\nDataRate\tUnits\n100\tinch\n",
                      "line 3: unknown Units 'inch' (expected m, cm or mm)"),
    "cut.json": (b'{"Poses": [\n{"Bodies": []', "line 2, column 14: the file ends inside an object or "
                                               "an array: it is cut short"),
    "string_x.json": (b'{"Poses": [{"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": "1", '
                      b'"Y": 2, "Z": 3}}]}], "Timestamp": 0}]}',
                      "line 1, column 73: the position's X is not a number or null"),
    "no_poses.json": (b'{"name": "take"}', 'no "Poses" key: not a recording in the toolbox\'s JSON '
                                          'layout (nor a Kinect frame, which has "Bodies")'),
    "twice.json": (b'{"Poses": [{"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": 1, "Y": 2, '
                   b'"Z": 3}}, {"JointType": "A", "Position": {"X": 1, "Y": 2, "Z": 3}}]}], '
                   b'"Timestamp": 0}]}',
                   "line 1, column 95: the joint 'A' appears twice in pose 0"),
    "cut.xlsx": (workbook(SHEET)[:300], "the zip archive is truncated or damaged: the directory "
                                        "that ends it is missing"),
    "formula.xlsx": (workbook(SHEET), "sheet 1, cell C2: a formula without a saved value "
                                      "(=B2*2): open and save the file in Excel or LibreOffice, "
                                      "which compute and save it, or replace the formula by its "
                                      "value"),
    "bomb.xlsx": (workbook(b" " * (300 << 20)),
                  "xl/worksheets/sheet1.xml: declares 314572800 bytes inflated from 305762 "
                  "(1028 times), far more than XML deflates: refused as a decompression bomb"),
    "huge.mat": (HUGE_MAT, "variable data: a 1048576x1048576 double array of 1099511627776 "
                           "values, but its data holds 2"),
    "cut.c3d": (b"\x02\x50" + b"\x00" * 100, "the header block (bytes 0 to 512) is past the end of "
                                            "the file (102 bytes): the file is truncated"),
    "key.c3d": (b"\x02\x51".ljust(512, b"\x00") + b"\x00\x00\x01\x54".ljust(512, b"\x00"),
                "the header's second byte is 0x51, not 0x50, the key of a C3D file of 3D points"),
    "empty.c3d": (b"\x02\x50".ljust(512, b"\x00") + b"\x00\x00\x01\x54".ljust(512, b"\x00"),
                  "the file has no 3D points (POINT:USED is 0)"),
    "processor.c3d": (b"\x02\x50".ljust(512, b"\x00") + b"\x00\x00\x01\x60".ljust(512, b"\x00"),
                      "the processor type byte (byte 4 of block 2) is 96, not 84 (Intel), 85 (DEC) "
                      "or 86 (MIPS)"),
}


def digest(path):
    with open(path, "rb") as handle:
        return hashlib.sha256(handle.read()).hexdigest()


def run(*arguments, limit_file_size=None):
    def limit():
        if limit_file_size is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write() then fails with EFBIG
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_file_size, limit_file_size))
    return subprocess.run([TOOL, *arguments], capture_output=True, timeout=300, preexec_fn=limit)


class BadInput(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="jitter-bad-")
        self.output = os.path.join(self.folder, "out.tsv")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def assertRefused(self, result, error):
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertEqual(result.stdout, b"")
        self.assertEqual(result.stderr.decode("utf-8", "replace"), "error: " + error + "\n")

    def test_every_bad_file(self):
        for name, (content, error) in BAD_FILES.items():
            with self.subTest(file=name):
                path = os.path.join(self.folder, name)
                with open(path, "wb") as handle:
                    handle.write(content)
                before = digest(path)
                self.assertRefused(run(path, self.output), path + ": " + error)
                self.assertFalse(os.path.exists(self.output))
                self.assertEqual(digest(path), before)
                os.remove(path)
        self.assertEqual(os.listdir(self.folder), [])

    def test_paths_that_are_not_files(self):
        # A folder is a recording of one pose per file, here none.
        self.assertRefused(run(self.folder, self.output),
                           self.folder + ": no frames: no file named <name>_<index>.json (or csv, "
                                         "tsv, txt, xlsx, mat) in the folder")
        self.assertRefused(run("/etc/hostname/take.tsv", self.output),
                           "/etc/hostname/take.tsv: cannot open: Not a directory")
        self.assertRefused(run(os.path.join(self.folder, "none.tsv"), self.output),
                           os.path.join(self.folder, "none.tsv") + ": cannot open: No such file or directory")
        self.assertFalse(os.path.exists(self.output))

    def test_folders_of_frames_that_are_not_one_recording(self):
        frames = os.path.join(self.folder, "frames")
        os.mkdir(frames)
        pose = (b'{"Bodies": [{"Joints": [{"JointType": "A", "Position": {"X": 1, "Y": 2, '
                b'"Z": 3}}]}], "Timestamp": %d}')
        for name, content in (("pose_0.json", pose % 0), ("pose_2.json", pose % 2)):
            with open(os.path.join(frames, name), "wb") as handle:
                handle.write(content)
        self.assertRefused(run(frames, self.output),
                           frames + ": the frame of index 1 is missing (after pose_0.json)")
        with open(os.path.join(frames, "pose_1.tsv"), "wb") as handle:
            handle.write(HEADER + b"1\t1\t2\t3\n")
        error = run(frames, self.output).stderr.decode()
        self.assertIn(": frames with different extensions, ", error)
        os.remove(os.path.join(frames, "pose_1.tsv"))
        with open(os.path.join(frames, "take_2.json"), "wb") as handle:
            handle.write(pose % 3)
        self.assertRefused(run(frames, self.output),
                           frames + ": pose_2.json and take_2.json have the same index (2)")
        self.assertFalse(os.path.exists(self.output))
        shutil.rmtree(frames)

    def take(self, content, name="take.tsv"):
        path = os.path.join(self.folder, name)
        with open(path, "wb") as handle:
            handle.write(content)
        return path

    def test_full_disk_keeps_the_previous_output(self):
        rows = b"".join(b"%d\t%d.5\t2\t3\n" % (p, p) for p in range(2000))
        path = self.take(HEADER + rows)
        with open(self.output, "w") as handle:
            handle.write("previous result\n")
        result = run(path, self.output, limit_file_size=4096)
        self.assertRefused(result, self.output + ": write failed: File too large")
        with open(self.output) as handle:
            self.assertEqual(handle.read(), "previous result\n")
        self.assertEqual(sorted(os.listdir(self.folder)), ["out.tsv", "take.tsv"])

    def test_filter_parameters(self):
        path = self.take(HEADER + b"0\t0\t0\t0\n1\t5\t0\t0\n2\t0\t0\t0\n")
        for options, error in ((["--threshold", "-1"], "VelocityThreshold must be a finite number of m/s "
                                                       "greater than 0, got -1"),
                               (["--threshold", "nan"], "--threshold expects a number, got 'nan'"),
                               (["--threshold", "inf"], "--threshold expects a number, got 'inf'"),
                               (["--window", "-2"], "Window must be a finite number greater than or "
                                                    "equal to 0, got -2"),
                               (["--window", "nan"], "--window expects a number, got 'nan'")):
            with self.subTest(options=options):
                result = run(path, self.output, *options)
                expected_code = 2 if "expects" in error else 1
                self.assertEqual(result.returncode, expected_code)
                self.assertEqual(result.stderr.decode(), "error: " + error + "\n")
                self.assertFalse(os.path.exists(self.output))

    def test_recordings_the_filter_refuses_or_passes(self):
        one_pose = self.take(HEADER + b"0\t1\t2\t3\n", "one.tsv")
        result = run(one_pose, self.output)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn(b"single time step", result.stderr)
        self.assertEqual(result.stdout, b"jumps=0 twitches=0 corrected_points=0 poses=1 joints=1\n")
        os.remove(self.output)
        # A window longer than the recording is the rest of the recording: at pose 1 that is
        # 2 poses (T-1-p), so the jump ends at pose 2 and corrects pose 1 only; pose 2 then
        # has a 1-pose window and is held.
        short = self.take(HEADER + b"0\t0\t0\t0\n1\t5\t0\t0\n2\t5\t0\t0\n3\t5\t0\t0\n", "short.tsv")
        result = run(short, self.output, "--window", "60", "--window-unit", "s")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout, b"jumps=1 twitches=0 corrected_points=1 poses=4 joints=1\n")

    def test_odd_but_fine(self):
        plain = self.take(HEADER + b"0\t0\t0\t0\n1\t5\t0\t0\n2\t0\t0\t0\n3\t0\t0\t0\n", "plain.tsv")
        dressed = self.take(b"\xef\xbb\xbf" + (HEADER + b"0\t0\t0\t0\n1\t5\t0\t0\n2\tnan\t0\t0\n3\t0\t0\t0")
                            .replace(b"\n", b"\r\n"), "dressed.tsv")
        expected = run(plain, self.output).stdout
        self.assertEqual(expected, b"jumps=0 twitches=1 corrected_points=1 poses=4 joints=1\n")
        # With a byte-order mark, CRLF, no final newline and a nan (missing) sample the
        # twitch cannot be bounded (the return is missing): it is left, nothing counted.
        result = run(dressed, self.output)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout, b"jumps=0 twitches=0 corrected_points=0 poses=4 joints=1\n")
        qtm = self.take(b"NO_OF_FRAMES\t3\nFREQUENCY\t10\nMARKER_NAMES\tA\n1\t2\t3\n1\t2\t3\n", "short_qtm.tsv")
        result = run(qtm, self.output)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn(b"warning: " + qtm.encode() + b": NO_OF_FRAMES says 3 but the file has 2 data rows",
                      result.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
