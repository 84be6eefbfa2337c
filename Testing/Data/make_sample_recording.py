#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes sample_recording.tsv: a small synthetic motion-capture take made by this project.

Six joints of a person swaying and waving for 10 s at 30 Hz, in metres, with tracking
artifacts put in on purpose: twitches (one or two poses thrown far away, then back) and
jumps (a joint that moves somewhere new between two tracked poses). Deterministic: the
same file every time it is run.

    python3 make_sample_recording.py [OUTPUT]
"""
import math
import random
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


def main():
    output = sys.argv[1] if len(sys.argv) > 1 else "sample_recording.tsv"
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
            row.extend(a + noise.gauss(0.0, 0.002) for a in position)
        rows.append(row)

    with open(output, "w", newline="\n") as handle:
        handle.write("Subject\tsynthetic sample\n")
        handle.write("LengthUnit\tm\n")
        header = ["Timestamp"] + ["%s_%s" % (n, a) for n in names for a in "XYZ"]
        handle.write("\t".join(header) + "\n")
        for row in rows:
            handle.write("\t".join(repr(v) for v in row) + "\n")


if __name__ == "__main__":
    main()
