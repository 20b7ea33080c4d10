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
import sys
from pathlib import Path

from png_read import read_png


def read_grey_png(path):
    _, _, channels, rows = read_png(path)
    if channels != 1:
        sys.exit(f"{path}: expected a greyscale mask")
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
