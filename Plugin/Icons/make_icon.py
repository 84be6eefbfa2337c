#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Draws the filter's icon, JitterCorrection.png (32 x 32, RGBA): a trajectory with a
twitch (grey spike) and the corrected trajectory over it (blue), with plain Python so that
the build needs nothing more. Run it again after changing the drawing:

    python3 Plugin/Icons/make_icon.py
"""
import os
import struct
import zlib

SIZE = 32
SUPER = 8  # samples per pixel along each axis, for smooth edges


def segments_distance(px, py, segments):
    best = float("inf")
    for (ax, ay), (bx, by) in segments:
        dx, dy = bx - ax, by - ay
        t = max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)))
        cx, cy = ax + t * dx, ay + t * dy
        best = min(best, ((px - cx) ** 2 + (py - cy) ** 2) ** 0.5)
    return best


def polyline(points):
    return list(zip(points[:-1], points[1:]))


# In pixels, y down. The raw trajectory jumps up for two poses and comes back.
raw = polyline([(2, 22), (8, 20), (12, 19), (14, 5), (17, 5), (19, 18), (24, 16), (30, 12)])
corrected = polyline([(2, 22), (8, 20), (12, 19), (19, 18), (24, 16), (30, 12)])
layers = [  # drawn in order: (segments, half width, RGB)
    (raw, 1.1, (150, 150, 150)),
    (corrected, 1.6, (31, 119, 180)),
]
dots = [((14, 5), 2.2, (214, 39, 40)), ((17, 5), 2.2, (214, 39, 40))]  # the twitch's poses

rows = []
for y in range(SIZE):
    row = bytearray([0])  # PNG filter: none
    for x in range(SIZE):
        rgba = [0.0, 0.0, 0.0, 0.0]
        for sy in range(SUPER):
            for sx in range(SUPER):
                px, py = x + (sx + 0.5) / SUPER, y + (sy + 0.5) / SUPER
                colour = None
                for segments, half, rgb in layers:
                    if segments_distance(px, py, segments) <= half:
                        colour = rgb
                for (cx, cy), radius, rgb in dots:
                    if (px - cx) ** 2 + (py - cy) ** 2 <= radius ** 2:
                        colour = rgb
                if colour:
                    for c in range(3):
                        rgba[c] += colour[c]
                    rgba[3] += 255
        samples = SUPER * SUPER
        alpha = rgba[3] / samples
        covered = rgba[3] / 255 or 1
        row += bytes([int(rgba[0] / covered), int(rgba[1] / covered), int(rgba[2] / covered),
                      int(round(alpha))])
    rows.append(bytes(row))


def chunk(kind, body):
    return (struct.pack(">I", len(body)) + kind + body +
            struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))


png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 6, 0, 0, 0))
       + chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b""))
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "JitterCorrection.png")
with open(path, "wb") as handle:
    handle.write(png)
print(path)
