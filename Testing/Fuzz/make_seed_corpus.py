#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the fuzzers' seed corpus (corpus/<target>/): small inputs of each format made by
this project, a few malformed ones, and encoded recordings for the correction target.

    python3 make_seed_corpus.py
"""
import os
import struct
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "Data")


def head(name, lines):
    with open(os.path.join(DATA, name)) as handle:
        return "".join(handle.readlines()[:lines])


WIDE = {
    "sample_head.tsv": head("sample_recording.tsv", 12),
    "comma.csv": "Timestamp,A_X,A_Y,A_Z\r\n0,1,2,3\r\n0.5,1,nan,3\r\n",
    "metadata.tsv": "Subject\tS1\nLengthUnit\tcm\nTimestamp\tA X\tA Y\tA Z\n0\t1\t2\t3\n1\t+4\t5e-3\t6\n",
    "bom_dots.tsv": "\ufeffTimestamp\tHead.x\tHead.y\tHead.z\n0\t0\t0\t0\n",
    "ragged.tsv": "Timestamp\tA_X\tA_Y\tA_Z\n0\t1\t2\n",
    "header_only.tsv": "Timestamp\tA_X\tA_Y\tA_Z\n",
    # A zip signature opening the first line, and a later one naming a workbook part.
    "zip_signatures.tsv": b"PK\x03\x04Subject\tS1\nTrial PK\x03\x04" + bytes(22) + b"\x04\x00\0\0"
                          b"xl/s\t2\nTimestamp\tA X\tA Y\tA Z\n0\t1\t2\t3\n",
}
QTM = {
    "sample_head.tsv": head("sample_recording_qtm.tsv", 16),
    "no_time_row.tsv": "NO_OF_FRAMES\t2\nFREQUENCY\t100\nMARKER_NAMES\tA\tB\n1\t2\t3\t4\t5\t6\n1\t2\t3\t4\t5\t6\n",
    "six_d.tsv": "NO_OF_FRAMES\t1\nDATA_INCLUDED\t6D\n",
}
TRC = {
    "sample_head.trc": head("sample_recording.trc", 14),
    "short_rows.trc": "PathFileType\t4\nDataRate\tNumFrames\tUnits\n100\t2\tm\nFrame#\tTime\tA\t\t\n"
                      "\t\tX1\tY1\tZ1\n1\t0\t1\t\t3\n2\t0.01\n",
}


def recording(flags, threshold, unit, window, method, joints, poses):
    """The byte layout FuzzCorrection.cxx reads with every flag for raw doubles off."""
    data = bytes([flags, threshold, unit, window, method, joints - 1])
    for p in range(poses):
        data += bytes([8])
        for j in range(joints * 3):
            value = 127 + (40 if (p == 3 and j == 0) else 0) + (p % 3)
            data += bytes([value if (p, j) != (6, 1) else 255])
    return data


CORRECTION = {
    "twitch": recording(0, 16, 0, 5, 0, 2, 12),
    "seconds_cubic": recording(0, 16, 1, 16, 2, 1, 20),
    "zeros_akima": recording(16, 8, 0, 3, 4, 3, 10),
    "raw_doubles": bytes([3]) + struct.pack("<d", -1.0) + bytes([0]) + struct.pack("<d", 2.5),
}
def knots_and_queries(kind, joints, poses, uneven):
    """The byte layout FuzzReinterpolation.cxx reads: a smooth recording whose every fifth
    pose starts two samples to estimate, with a missing sample now and then."""
    data = bytes([kind, joints - 1])
    for p in range(poses):
        data += bytes([0x80 | (30 + p % 12) if uneven else 4])
        for j in range(joints):
            role = 4 + (p + j) % 2 if p % 5 in (1, 2) else 6 if p % 7 == 3 else 0
            data += bytes([role] + [127 + ((p * (a + 1) + j) % 9) for a in range(3)])
    return data


def small_c3d(rows):
    """A C3D as the project's sample is written (Intel, 16-bit integers, analog channels),
    of two joints and a few frames, the second missing in the last one."""
    sys.path.insert(0, DATA)
    import make_sample_recording as sample
    table = [[p / 30.0, 0.1 * p, 0.2, 1.5, -0.3, 0.01 * p, 2.0] for p in range(rows)]
    table[-1][4:7] = [None, None, None]
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "seed.c3d")
        sample.write_c3d(path, ["LASI", "RASI"], table)
        with open(path, "rb") as handle:
            return handle.read()


C3D = {
    "three_frames.c3d": small_c3d(3),
    "header_only.c3d": small_c3d(3)[:1024],
}
POSE = ('{"Bodies": [{"Joints": [{"JointType": "Head", "Position": {"X": 0.1, "Y": NaN, "Z": '
        'null}}, {"JointType": "Neck", "TrackingState": "Inferred", "Position": {"X": 1, "Y": 2, '
        '"Z": 3}}]}], "Timestamp": %s}')
JSON = {
    "toolbox.json": '{"name": "take", "processing_steps": [{"processing_type": "trim"}], '
                    '"Poses": [' + ", ".join(POSE % t for t in ("0.0", "0.5", "1.0")) + "]}",
    "frame_utf16.json": ('{"FrameID": 7, "Timestamp": 637641867152956553, "Bodies": [{"Joints": '
                         '[{"JointType": "Head", "TrackingState": "Tracked", "Position": {"X": 1, '
                         '"Y": 2, "Z": 3}}]}]}').encode("utf-16-le"),
    "no_body.json": '{"Poses": [{"Bodies": [], "Timestamp": 0}, ' + POSE % "1" + "]}",
    "cut.json": '{"Poses": [' + POSE % "0",
    # A key given twice: a dictionary keeps one, at its first place, with the later value.
    "repeated_key.json": '{"name": "a", "Date recording": 1, "name": "b", "Poses": ['
                         + POSE % "0" + "]}",
}


def small_xlsx(rows, cut=False):
    """A workbook laid out as openpyxl writes one: the table in sheet 1, metadata in sheet 2."""
    import io
    import zipfile
    def sheet(cells):
        body = "".join(
            "<row r=\"%d\">%s</row>" % (r + 1, "".join(
                '<c r="%s%d" t="inlineStr"><is><t>%s</t></is></c>' % (chr(65 + c), r + 1, v)
                if isinstance(v, str) else '<c r="%s%d"><v>%r</v></c>' % (chr(65 + c), r + 1, v)
                for c, v in enumerate(row)))
            for r, row in enumerate(cells))
        return ('<worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main">'
                "<sheetData>%s</sheetData></worksheet>" % body)
    main = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
    parts = {
        "[Content_Types].xml": '<Types xmlns="http://schemas.openxmlformats.org/package/2006/'
                               'content-types"/>',
        "xl/workbook.xml": '<workbook xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/'
                           'main" xmlns:r="%s"><sheets><sheet name="Sheet" sheetId="1" r:id="rId1"/>'
                           '<sheet name="Metadata" sheetId="2" r:id="rId2"/></sheets></workbook>'
                           % main,
        "xl/_rels/workbook.xml.rels":
            '<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">'
            '<Relationship Id="rId1" Type="%s/worksheet" Target="worksheets/sheet1.xml"/>'
            '<Relationship Id="rId2" Type="%s/worksheet" Target="worksheets/sheet2.xml"/>'
            "</Relationships>" % (main, main),
        "xl/worksheets/sheet1.xml": sheet([["Timestamp", "A_X", "A_Y", "A_Z"]] + rows),
        "xl/worksheets/sheet2.xml": sheet([["name", "take"], ["processing_steps", "[]"]]),
    }
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, text in parts.items():
            # A fixed date: the seeds are the same bytes whenever they are made.
            entry = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
            archive.writestr(entry, text, compress_type=zipfile.ZIP_DEFLATED)
    data = out.getvalue()
    return data[:len(data) // 2] if cut else data


XLSX = {
    "three_rows.xlsx": small_xlsx([[0.0, 1.5, 2.0, 3.0], [0.5, 1.0, "nan", 3.0], [1.0, 4, 5, 6]]),
    "cut.xlsx": small_xlsx([[0.0, 1.5, 2.0, 3.0]], cut=True),
}


def small_mat(rows, cut=False):
    """The layout the toolbox's save_mat writes through scipy: a struct `data` of metadata
    fields and Poses, a struct of row vectors. Made by scipy when it is there (it is one of
    the dependencies), so the seeds are savemat's own bytes."""
    import io
    import scipy.io
    poses = {"Timestamp": [r[0] for r in rows], "A_X": [r[1] for r in rows],
             "A_Y": [r[2] for r in rows], "A_Z": [r[3] for r in rows]}
    out = io.BytesIO()
    scipy.io.savemat(out, {"data": {"name": "take", "processing_steps": [
        {"processing_type": "trim", "start": 0.5}], "Poses": poses}})
    data = bytearray(out.getvalue())
    data[20:116] = b" " * 96  # the header's creation date: the same bytes every time
    data = bytes(data)
    return data[:len(data) // 2] if cut else data


MAT = {
    "three_rows.mat": small_mat([[0.0, 1.5, 2.0, 3.0], [0.5, 1.0, float("nan"), 3.0],
                                 [1.0, 4, 5, 6]]),
    "cut.mat": small_mat([[0.0, 1.5, 2.0, 3.0]], cut=True),
}
REINTERPOLATION = {
    f"{name}{'_uneven' if uneven else ''}": knots_and_queries(kind, 2, 40, uneven)
    for kind, name in enumerate(("linear", "cubic", "pchip", "akima"))
    for uneven in (False, True)
}
OPTIONS = {
    "full": b"in.tsv\0out.tsv\0--threshold\x001.5\0--window\x000.2\0--window-unit\0s\0--method\0pchip",
    "bad": b"--threshold\0fast\0--frobnicate",
}

# Doubles of each layout the writers' numbers take: coordinates, timestamps, "0.000ddd",
# scientific, integers, and the edges (subnormal, largest, above 2^53).
NUMBERS = {
    "coordinates": struct.pack("<8d", -0.0456607060891073, 1.0444834236526488,
                               1983.7508437340732, -0.07237191359744942, 0.008333333333333333,
                               12345678.25, 123456789.25, 1e-05),
    "edges": struct.pack("<8d", 0.0, -0.0, 5e-324, 1.7976931348623157e308, 2.0 ** 70,
                         123000.0, 0.000123, 1e100),
}

for target, seeds in (("fuzz_wide_table", WIDE), ("fuzz_qualisys_tsv", QTM), ("fuzz_trc", TRC),
                      ("fuzz_c3d", C3D), ("fuzz_toolbox_json", JSON), ("fuzz_xlsx", XLSX),
                      ("fuzz_mat", MAT),
                      ("fuzz_any_table", {**WIDE, **QTM, **TRC, **C3D, **JSON, **XLSX, **MAT}),
                      ("fuzz_correction", CORRECTION), ("fuzz_reinterpolation", REINTERPOLATION),
                      ("fuzz_shortest_number", NUMBERS), ("fuzz_options", OPTIONS)):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    for name, content in seeds.items():
        mode = "wb" if isinstance(content, bytes) else "w"
        with open(os.path.join(folder, name), mode) as handle:
            handle.write(content)
