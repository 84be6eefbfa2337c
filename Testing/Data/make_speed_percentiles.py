#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes sample_recording_speeds.tsv: each joint's speeds in sample_recording.tsv as NumPy
computes them (np.percentile's default method), the expected values of the speed
percentiles tests. Needs NumPy (ParaView's pvpython has it):

    pvpython Testing/Data/make_speed_percentiles.py
"""
import math
import os

import numpy

HERE = os.path.dirname(os.path.abspath(__file__))


def read_sample(path):
    """Timestamps and per-joint (x, y, z) rows of a wide table: lines before the header are
    metadata; empty cells and "nan" are missing."""
    times, rows, names = [], [], None
    with open(path) as handle:
        for line in handle:
            cells = line.rstrip("\n").split("\t")
            if names is None:
                if cells[0] == "Timestamp":
                    names = [cells[c][:-2] for c in range(1, len(cells), 3)]
                continue
            times.append(float(cells[0]))
            rows.append([float(c) if c not in ("", "nan") else math.nan for c in cells[1:]])
    return times, numpy.array(rows).reshape(len(times), len(names), 3), names


def main():
    times, positions, names = read_sample(os.path.join(HERE, "sample_recording.tsv"))
    steps = numpy.diff(numpy.array(times))
    lines = ["Joint\tMeasuredSteps\tPercentile50\tPercentile90\tPercentile99\tPercentile99_9"
             "\tMaximum\tStepsAboveOne"]
    for j, name in enumerate(names):
        moves = positions[1:, j] - positions[:-1, j]
        speeds = numpy.sqrt((moves * moves).sum(axis=1)) / steps
        speeds = speeds[~numpy.isnan(speeds)]
        values = [numpy.percentile(speeds, q) for q in (50, 90, 99, 99.9)] + [speeds.max()]
        lines.append("\t".join([name, str(len(speeds))] + [repr(float(v)) for v in values] +
                               [str(int((speeds > 1.0).sum()))]))
    with open(os.path.join(HERE, "sample_recording_speeds.tsv"), "w") as handle:
        handle.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
