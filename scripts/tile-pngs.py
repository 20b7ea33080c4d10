#!/usr/bin/env python3
"""Tiles PNG pictures of one size into a grid, each shrunk by an integer factor, with a white gap
between them: `tile-pngs.py OUT.png COLUMNS SHRINK A.png B.png ...` (row by row). For the
README's before / after pictures; only the standard library (8-bit RGB or RGBA PNGs, as dtf writes;
scripts/png_read.py)."""
import os
import struct
import sys
import zlib

from png_read import read_png


def read_rgb(path):
    """(width, height, rows of RGB bytes), alpha dropped."""
    width, height, channels, rows = read_png(path)
    if channels == 1:
        sys.exit(f"{path}: expected an RGB or RGBA PNG")
    if channels == 4:
        rows = [bytes(v for i, v in enumerate(r) if i % 4 != 3) for r in rows]
    return width, height, rows


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    out, columns, shrink, files = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
    pictures = [read_rgb(f) for f in files]
    w, h = pictures[0][0] // shrink, pictures[0][1] // shrink
    if any(p[0] // shrink != w or p[1] // shrink != h for p in pictures):
        sys.exit("tile-pngs: the pictures must share one size")
    gap = 4
    rows_of_tiles = (len(pictures) + columns - 1) // columns
    width, height = columns * w + (columns - 1) * gap, rows_of_tiles * h + (rows_of_tiles - 1) * gap
    canvas = [bytearray(b"\xff" * (3 * width)) for _ in range(height)]
    for i, (_, _, rows) in enumerate(pictures):
        x0, y0 = (i % columns) * (w + gap), (i // columns) * (h + gap)
        for y in range(h):
            src = rows[y * shrink]
            line = canvas[y0 + y]
            for x in range(w):
                s = 3 * x * shrink
                line[3 * (x0 + x):3 * (x0 + x) + 3] = src[s:s + 3]
    raw = b"".join(b"\x00" + bytes(r) for r in canvas)
    chunk = lambda kind, body: struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) + \
        chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    tmp = out + ".tmp"
    open(tmp, "wb").write(png)
    os.replace(tmp, out)
    print(f"wrote {out} ({width}x{height}, {len(pictures)} pictures)")


if __name__ == "__main__":
    main()
