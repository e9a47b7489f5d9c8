#!/usr/bin/env python3
"""png_vessel.py FILE.png [--expect vertical|horizontal] [--min-pixels N]

Finds the vessel in a render-proc screenshot by its colour and prints its bounding box as
JSON. render-proc/render/palette.h draws the load, and only the load, orange (kLoad = 1.00,
0.45, 0.05 before lighting): red dominant, green 0.25..0.65 of red, blue under 0.25 of red,
the same test as tests/render/screenshot_test.cc. --expect vertical: exit 1 unless at least
N (default 200) such pixels exist and the box is at least twice as tall as wide (horizontal: wide).

PNG decoding with zlib + struct only (no PIL): 8-bit RGB or RGBA, non-interlaced, the five
filter types of the PNG spec. That is what stb_image_write (render-proc's writer) produces.
"""
import argparse
import json
import struct
import sys
import zlib


def read_png(path):
    """(width, height, channels, rows): rows is a list of bytes objects, one per scanline."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, header = 8, [], None
    while pos + 8 <= len(data):
        (length,) = struct.unpack_from(">I", data, pos)
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise ValueError(f"{path}: no IHDR")
    width, height, depth, colour, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace != 0:
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        base = y * (stride + 1)
        kind = raw[base]
        line = bytearray(raw[base + 1:base + 1 + stride])
        if kind == 1:
            for i in range(channels, stride):
                line[i] = (line[i] + line[i - channels]) & 0xFF
        elif kind == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 0xFF
        elif kind == 3:
            for i in range(stride):
                left = line[i - channels] if i >= channels else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 0xFF
        elif kind == 4:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                b = prev[i]
                c = prev[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 0xFF
        elif kind != 0:
            raise ValueError(f"{path}: bad filter type {kind} in row {y}")
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def vessel_box(path):
    width, height, channels, rows = read_png(path)
    count, min_x, min_y, max_x, max_y = 0, width, height, -1, -1
    for y, row in enumerate(rows):
        for x in range(width):
            i = x * channels
            r, g, b = row[i], row[i + 1], row[i + 2]
            if r > 100 and 0.25 * r < g < 0.65 * r and b < 0.25 * r:
                count += 1
                min_x, max_x = min(min_x, x), max(max_x, x)
                min_y, max_y = min(min_y, y), max(max_y, y)
    box_w = max_x - min_x + 1 if count else 0
    box_h = max_y - min_y + 1 if count else 0
    return {"file": path, "image": [width, height], "orange_pixels": count,
            "box": [min_x, min_y, max_x, max_y] if count else None, "width": box_w, "height": box_h}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("png")
    p.add_argument("--expect", choices=("vertical", "horizontal"))
    p.add_argument("--min-pixels", type=int, default=200)
    a = p.parse_args()
    box = vessel_box(a.png)
    ok = True
    if a.expect:
        ok = box["orange_pixels"] >= a.min_pixels
        if a.expect == "vertical":
            ok = ok and box["height"] >= 2 * box["width"]
        else:
            ok = ok and box["width"] >= 2 * box["height"]
    box["ok"] = ok
    print(json.dumps(box))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
