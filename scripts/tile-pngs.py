#!/usr/bin/env python3
"""Tiles PNG pictures of one size into a grid, each shrunk by an integer factor and labelled with
nothing but its position: `tile-pngs.py OUT.png COLUMNS SHRINK A.png B.png ...` (row by row). For the
README's before / after pictures; only the standard library (8-bit RGB or RGBA PNGs, as dtf writes)."""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG file")
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                sys.exit(f"{path}: expected an 8-bit RGB or RGBA PNG")
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * bpp + 1
    rows, prev = [], bytearray(width * bpp)
    for y in range(height):
        f, line = raw[y * stride], bytearray(raw[y * stride + 1:(y + 1) * stride])
        for x in range(len(line)):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line) if bpp == 3 else bytes(v for i, v in enumerate(line) if i % 4 != 3))
        prev = line
    return width, height, rows


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    out, columns, shrink, files = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
    pictures = [read_png(f) for f in files]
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
    import os
    os.replace(tmp, out)
    print(f"wrote {out} ({width}x{height}, {len(pictures)} pictures)")


if __name__ == "__main__":
    main()
