#!/usr/bin/env python3
"""Scores `dtf detect` on frames that carry one labelled pixel each (a labels.json as the real
captures of the project's checks have it: {"NNNN": {"main_object": {"category": C or null,
"uv": [u, v]}}}), from the RESULT.json files and masks `dtf detect --out DIR/NNNN.json` wrote.

A frame whose main object has a category passes when a detection of that category with a score
of at least --min-score has the labelled pixel in its mask. A frame whose main object has none
passes when no detection at that score covers the pixel. Every other confident detection is
listed, so that a reader can say which are unlabelled objects of the background. A detection the
pipeline dropped before the pose (no valid depth under its mask, or a distractor by the point
classifier: "dropped" in RESULT.json) is no output object: it is listed apart and passes or fails
nothing.

Only the standard library: the masks are the 8-bit greyscale PNGs dtf writes."""
import argparse
import json
import struct
import sys
import zlib
from pathlib import Path


def read_grey_png(path):
    data = Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG file")
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour != 0:
                sys.exit(f"{path}: expected an 8-bit greyscale PNG (depth {depth}, colour type {colour})")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    rows, prev, stride = [], bytearray(width), width + 1
    for y in range(height):
        f, line = raw[y * stride], bytearray(raw[y * stride + 1:(y + 1) * stride])
        for x in range(width):
            a = line[x - 1] if x else 0
            b = prev[x]
            c = prev[x - 1] if x else 0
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
        rows.append(line)
        prev = line
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--labels", required=True, help="labels.json")
    ap.add_argument("--results", required=True, help="folder of dtf detect's NNNN.json and masks")
    ap.add_argument("--min-score", type=float, default=0.5)
    args = ap.parse_args()
    labels = json.loads(Path(args.labels).read_text())
    passed = 0
    for frame, label in sorted(labels.items()):
        result_file = Path(args.results) / f"{frame}.json"
        if not result_file.exists():
            sys.exit(f"{result_file}: missing (run dtf detect --out on frame {frame})")
        result = json.loads(result_file.read_text())
        u, v = label["main_object"]["uv"]
        want = label["main_object"]["category"]
        on_pixel, others, dropped = [], [], []
        for k, obj in enumerate(result["objects"]):
            if obj["score"] < args.min_score:
                continue
            if "dropped" in obj:
                dropped.append(f'{obj["category"]} {obj["score"]:.2f} ({obj["dropped"]})')
                continue
            mask = read_grey_png(Path(args.results) / f"{frame}_mask_{k}.png")
            entry = f'{obj["category"]} {obj["score"]:.2f} at ({obj["center_px"][0]:.0f}, {obj["center_px"][1]:.0f})'
            (on_pixel if mask[v][u] else others).append((obj["category"], entry))
        if want:
            ok = any(c == want for c, _ in on_pixel)
        else:
            ok = not on_pixel
        passed += ok
        print(f'{frame} main object {want or "none"}: {"pass" if ok else "FAIL"}; '
              f'on it: {[e for _, e in on_pixel] or "nothing"}; elsewhere: {[e for _, e in others] or "nothing"}'
              + (f'; dropped before the pose: {dropped}' if dropped else ''))
    print(f"{passed} of {len(labels)} frames pass (score >= {args.min_score})")


if __name__ == "__main__":
    main()
