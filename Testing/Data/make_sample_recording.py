#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes a small synthetic motion-capture take, made by this project, in three formats.

Six joints (Kinect names) of a person swaying and waving for 10 s at 30 Hz, with tracking
artifacts put in on purpose: twitches (one or two poses thrown far away, then back), jumps
(a joint that moves somewhere new between two tracked poses) and a dropout (the left foot
not tracked for five poses). Deterministic: the same files every time it is run.

- sample_recording.tsv: a wide joint table in metres; the dropout is written "nan";
- sample_recording_qtm.tsv: the same take as a Qualisys TSV export, in millimetres; the
  dropout is written 0.000 as QTM does for an untracked marker;
- sample_recording.trc: the same take as a TRC file, in millimetres; the dropout is empty
  cells;
- sample_recording.c3d: the same take as a C3D file (Intel, 16-bit integers in steps of
  0.1 mm, as many capture systems store them), with two analog channels sampled four times
  per frame; the dropout is invalid samples (a negative residual word).

    python3 make_sample_recording.py [FOLDER]
"""
import math
import os
import random
import struct
import sys

RATE = 30.0
POSES = 300
JOINTS = {
    # name: (rest position x, y, z; sway amplitude; sway frequency in Hz)
    "Head": ((0.00, 1.65, 2.50), 0.03, 0.4),
    "Neck": ((0.00, 1.45, 2.50), 0.025, 0.4),
    "SpineBase": ((0.00, 0.95, 2.52), 0.015, 0.4),
    "HandLeft": ((-0.35, 0.90, 2.40), 0.06, 0.9),
    "HandRight": ((0.35, 1.10, 2.35), 0.05, 1.1),
    "FootLeft": ((-0.12, 0.05, 2.55), 0.005, 0.2),
}
# (joint, first pose, number of poses, displacement in m): thrown away, then back.
TWITCHES = [("HandRight", 40, 1, (0.45, 0.10, -0.20)),
            ("Head", 95, 2, (0.00, 0.35, 0.30)),
            ("HandLeft", 150, 1, (-0.30, -0.25, 0.10)),
            ("FootLeft", 222, 1, (0.00, 0.40, 0.00))]
# (joint, pose, displacement in m): from this pose on the joint is tracked elsewhere.
JUMPS = [("HandLeft", 70, (0.25, 0.20, 0.00)),
         ("HandRight", 180, (-0.30, 0.00, 0.15)),
         ("SpineBase", 260, (0.00, 0.00, -0.28))]


# (joint, first pose, number of poses): not tracked.
DROPOUTS = [("FootLeft", 120, 5)]


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    noise = random.Random(20261213)
    names = list(JOINTS)
    rows = []
    for p in range(POSES):
        t = p / RATE
        row = [t]
        for name in names:
            (x, y, z), amplitude, frequency = JOINTS[name]
            phase = 2.0 * math.pi * frequency * t
            position = [x + amplitude * math.sin(phase),
                        y + 0.5 * amplitude * math.sin(2.0 * phase + 0.3),
                        z + 0.3 * amplitude * math.cos(phase)]
            for joint, pose, offset in JUMPS:
                if joint == name and p >= pose:
                    position = [a + b for a, b in zip(position, offset)]
            for joint, first, count, offset in TWITCHES:
                if joint == name and first <= p < first + count:
                    position = [a + b for a, b in zip(position, offset)]
            position = [a + noise.gauss(0.0, 0.002) for a in position]
            for joint, first, count in DROPOUTS:
                if joint == name and first <= p < first + count:
                    position = [None, None, None]
            row.extend(position)
        rows.append(row)
    write_table(os.path.join(folder, "sample_recording.tsv"), names, rows)
    write_qtm(os.path.join(folder, "sample_recording_qtm.tsv"), names, rows)
    write_trc(os.path.join(folder, "sample_recording.trc"), names, rows)
    write_c3d(os.path.join(folder, "sample_recording.c3d"), names, rows)


def millimetres(value, missing):
    return missing if value is None else "%.3f" % (value * 1000.0)


def write_table(path, names, rows):
    with open(path, "w", newline="\n") as handle:
        handle.write("Subject\tsynthetic sample\n")
        handle.write("LengthUnit\tm\n")
        header = ["Timestamp"] + ["%s_%s" % (n, a) for n in names for a in "XYZ"]
        handle.write("\t".join(header) + "\n")
        for row in rows:
            handle.write("\t".join("nan" if v is None else repr(v) for v in row) + "\n")


def write_qtm(path, names, rows):
    with open(path, "w", newline="\n") as handle:
        for key, value in (("NO_OF_FRAMES", len(rows)), ("NO_OF_CAMERAS", 6),
                           ("NO_OF_MARKERS", len(names)), ("FREQUENCY", int(RATE)),
                           ("NO_OF_ANALOG", 0), ("ANALOG_FREQUENCY", 0),
                           ("DESCRIPTION", "--"), ("TIME_STAMP", "2026-12-13, 10:00:00.000\t0.0"),
                           ("DATA_INCLUDED", "3D")):
            handle.write("%s\t%s\n" % (key, value))
        handle.write("MARKER_NAMES\t" + "\t".join(names) + "\n")
        handle.write("TRAJECTORY_TYPES\t" + "\t".join("Measured" for _ in names) + "\n")
        handle.write("Frame\tTime\t" + "\t".join("%s %s" % (n, a) for n in names for a in "XYZ")
                     + "\n")
        for p, row in enumerate(rows):
            cells = [str(p + 1), repr(row[0])] + [millimetres(v, "0.000") for v in row[1:]]
            handle.write("\t".join(cells) + "\n")


def write_trc(path, names, rows):
    with open(path, "w", newline="\n") as handle:
        handle.write("PathFileType\t4\t(X/Y/Z)\t%s\n" % os.path.basename(path))
        handle.write("DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate"
                     "\tOrigDataStartFrame\tOrigNumFrames\n")
        handle.write("%.2f\t%.2f\t%d\t%d\tmm\t%.2f\t1\t%d\n"
                     % (RATE, RATE, len(rows), len(names), RATE, len(rows)))
        handle.write("Frame#\tTime\t" + "\t\t\t".join(names) + "\t\t\n")
        handle.write("\t\t" + "\t".join("%s%d" % (a, i + 1) for i in range(len(names))
                                          for a in "XYZ") + "\n")
        handle.write("\n")
        for p, row in enumerate(rows):
            cells = [str(p + 1), repr(row[0])] + [millimetres(v, "") for v in row[1:]]
            handle.write("\t".join(cells) + "\n")


C3D_SCALE = 0.1  # mm per integer step
C3D_ANALOG_CHANNELS = 2
C3D_ANALOG_PER_FRAME = 4


def c3d_record(group, name, body):
    """A parameter record (group > 0) or a group record (group < 0), Intel numbers."""
    return struct.pack("<bb", len(name), group) + name.encode() + struct.pack(
        "<h", len(body) + 2) + body


def c3d_words(values):
    return struct.pack("<bB", 2, 1) + bytes([len(values)]) + struct.pack(
        "<%dh" % len(values), *values) + b"\0"


def c3d_word(value):
    return struct.pack("<bBh", 2, 0, value) + b"\0"


def c3d_real(value):
    return struct.pack("<bBf", 4, 0, value) + b"\0"


def c3d_text(values):
    width = max(len(v) for v in values)
    return struct.pack("<bBBB", -1, 2, width, len(values)) + b"".join(
        v.ljust(width).encode() for v in values) + b"\0"


def write_c3d(path, names, rows):
    parameters = b"".join([
        c3d_record(-1, "POINT", b"\0"), c3d_record(-2, "ANALOG", b"\0"),
        c3d_record(1, "USED", c3d_word(len(names))),
        c3d_record(1, "SCALE", c3d_real(C3D_SCALE)),
        c3d_record(1, "RATE", c3d_real(RATE)),
        c3d_record(1, "DATA_START", c3d_word(3)),
        c3d_record(1, "FRAMES", c3d_word(len(rows))),
        c3d_record(1, "LABELS", c3d_text(names)),
        c3d_record(1, "UNITS", c3d_text(["mm"])),
        c3d_record(2, "USED", c3d_word(C3D_ANALOG_CHANNELS)),
        c3d_record(2, "RATE", c3d_real(RATE * C3D_ANALOG_PER_FRAME)),
        c3d_record(2, "LABELS", c3d_text(["Force", "Trigger"])),
    ]) + b"\0\0"
    section = struct.pack("<BBBB", 1, 0x50, 1, 84) + parameters
    assert len(section) <= 512
    header = struct.pack("<BBhhhhhfhhf", 2, 0x50, len(names),
                         C3D_ANALOG_CHANNELS * C3D_ANALOG_PER_FRAME, 1, len(rows), 10,
                         C3D_SCALE, 3, C3D_ANALOG_PER_FRAME, RATE)
    frames = []
    for p, row in enumerate(rows):
        words = []
        for j in range(len(names)):
            x, y, z = row[1 + 3 * j:4 + 3 * j]
            if x is None:
                words += [0, 0, 0, -1]
            else:
                # Cameras 1 to 4 in the high byte, a residual of 5 steps in the low one.
                words += [round(v * 1000.0 / C3D_SCALE) for v in (x, y, z)] + [0x0F05]
        for sample in range(C3D_ANALOG_PER_FRAME):
            t = (p * C3D_ANALOG_PER_FRAME + sample) / (RATE * C3D_ANALOG_PER_FRAME)
            words += [round(1000.0 * math.sin(2.0 * math.pi * 1.5 * t)), 1 if p % 30 == 0 else 0]
        frames.append(struct.pack("<%dh" % len(words), *words))
    with open(path, "wb") as handle:
        handle.write(header.ljust(512, b"\0") + section.ljust(512, b"\0") + b"".join(frames))


if __name__ == "__main__":
    main()
