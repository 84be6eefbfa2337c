# SPDX-License-Identifier: BSD-3-Clause
"""PNG files for the GUI and picture tests, with Python's standard library only: a whole
X screen as a PNG, from the framebuffer an Xvfb started with `-fbdir` keeps in a file (XWD
format), and the size and colours of a PNG."""
import struct
import zlib

_FIELDS = ("header_size version format depth width height xoffset byte_order unit bit_order "
           "pad bits_per_pixel bytes_per_line visual_class red_mask green_mask blue_mask "
           "bits_per_rgb colormap_entries ncolors").split()


def xwd_to_png(xwd_path, png_path):
    """Converts a 24- or 32-bit TrueColor ZPixmap XWD file, cropped to what is not the
    black background of an empty screen; returns (width, height)."""
    with open(xwd_path, "rb") as handle:
        data = handle.read()
    header = dict(zip(_FIELDS, struct.unpack(">20I", data[:80])))
    if header["version"] != 7 or header["format"] != 2 or header["bits_per_pixel"] not in (24, 32):
        raise ValueError("%s: not a 24/32-bit ZPixmap XWD image" % xwd_path)
    width, height, stride = header["width"], header["height"], header["bytes_per_line"]
    step = header["bits_per_pixel"] // 8
    start = header["header_size"] + 12 * header["ncolors"]
    little = header["byte_order"] == 0
    shifts = []
    for mask in (header["red_mask"], header["green_mask"], header["blue_mask"]):
        shift = 0
        while mask and not (mask >> shift) & 1:
            shift += 1
        shifts.append((shift, mask))
    rows = []
    for y in range(height):
        line = data[start + y * stride:start + y * stride + width * step]
        row = bytearray([0])
        for x in range(0, width * step, step):
            pixel = int.from_bytes(line[x:x + step], "little" if little else "big")
            row += bytes(((pixel & mask) >> shift) & 255 for shift, mask in shifts)
        rows.append(bytes(row))

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))

    # The windows' extent: the rows and columns that are not all black.
    used_rows = [y for y, row in enumerate(rows) if any(row[1:])]
    if used_rows:
        top, bottom = used_rows[0], used_rows[-1] + 1
        columns = [x for x in range(width)
                   if any(rows[y][1 + 3 * x:4 + 3 * x] != b"\0\0\0" for y in used_rows)]
        left, right = columns[0], columns[-1] + 1
        rows = [b"\0" + row[1 + 3 * left:1 + 3 * right] for row in rows[top:bottom]]
        width, height = right - left, bottom - top
    with open(png_path, "wb") as handle:
        handle.write(b"\x89PNG\r\n\x1a\n" +
                     chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                     chunk(b"IDAT", zlib.compress(b"".join(rows), 6)) + chunk(b"IEND", b""))
    return width, height


def png_pixels(path):
    """(width, height, set of distinct RGB triples) of an 8-bit RGB or RGBA PNG."""
    with open(path, "rb") as handle:
        data = handle.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    offset, chunks, header = 8, [], None
    while offset < len(data):
        length, kind = struct.unpack(">I4s", data[offset:offset + 8])
        body = data[offset + 8:offset + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            chunks.append(body)
        offset += 12 + length
    width, height, depth, color = header[0], header[1], header[2], header[3]
    channels = {2: 3, 6: 4}[color]
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    colours, previous, position = set(), bytearray(stride), 0
    for _ in range(height):
        kind = raw[position]
        line = bytearray(raw[position + 1:position + 1 + stride])
        position += 1 + stride
        for i in range(stride):  # undo the PNG row filters
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        for x in range(0, stride, channels * 7):
            colours.add(bytes(line[x:x + 3]))
        previous = line
    assert depth == 8
    return width, height, colours
