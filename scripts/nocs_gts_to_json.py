#!/usr/bin/env python3
"""Converts the published NOCS ground truth (the `gts/` pickles) to the JSON file that
`dtf prepare nocs --gts FILE.json` reads (core/nocs/published_gt.h).

Usage: nocs_gts_to_json.py --out GTS.json PATH [PATH ...]
  PATH: a pickle, or a folder searched (recursively) for results_*.pkl, e.g. NOCS/gts
  (gts/val/results_val_*.pkl for CAMERA25 val, gts/real_test/results_real_test_*.pkl for REAL275
  test: one pickle per frame).

Needs Debian's python3-numpy (the pickles hold numpy arrays; the ones written by Python 2 are read
with encoding='latin1'). Of each pickle's dict it reads these fields and ignores the rest (the
result files also hold predictions, pred_*):
  image_path            the frame, e.g. "data/real/test/scene_1/0000": its last four components are
                        the frame id ("real/test/scene_1/0000", "camera/val/00000/0000")
  gt_class_ids   (N,)   NOCS class ids 1..6 (bottle, bowl, camera, can, laptop, mug)
  gt_bboxes      (N,4)  y1, x1, y2, x2 of the object's mask in pixels
  gt_RTs         (N,4,4) sRT: canonical (diagonal-1) coordinates -> camera, metres, OpenCV camera
                        frame (the NOCS code undoes its x/y negation with z_180_RT), taken as is
  gt_scales      (N,3)  canonical box extents (metric size = s * scales, s = cbrt(det(sR)))
  gt_handle_visibility (N,) 1/0: whether a mug's handle is visible (REAL275 test: annotated by hand)
Writes {"format": "dtf-nocs-gts", "version": 1, "frames": {ID: [{"class_id", "bbox", "sRT" (16,
row-major), "scales", "handle_visible"}, ...]}}, atomically. Errors name the pickle and exit 1.
"""
import argparse
import json
import os
import pickle
import sys
import tempfile

try:
    import numpy as np
except ImportError:
    sys.exit("nocs_gts_to_json.py: needs numpy (Debian: apt-get install python3-numpy)")

FIELDS = ["image_path", "gt_class_ids", "gt_bboxes", "gt_RTs", "gt_scales", "gt_handle_visibility"]


class GtsError(Exception):
    pass


def pickles_in(path):
    if os.path.isfile(path):
        return [path]
    if not os.path.isdir(path):
        raise GtsError(f"{path}: no such file or folder")
    found = []
    for folder, _, files in os.walk(path):
        found += [os.path.join(folder, f) for f in files if f.startswith("results_") and f.endswith(".pkl")]
    if not found:
        raise GtsError(f"{path}: no results_*.pkl below this folder (expected NOCS/gts/val or NOCS/gts/real_test)")
    return sorted(found)


def frame_id(image_path, where):
    parts = str(image_path).replace("\\", "/").rstrip("/").split("/")
    if len(parts) < 4 or parts[-4] not in ("camera", "real") or parts[-3] not in ("train", "val", "test"):
        raise GtsError(f"{where}: image_path {image_path!r} does not end in camera|real/<split>/<folder>/<frame>")
    return "/".join(parts[-4:])


def array(d, field, shape, where):
    if field not in d:
        raise GtsError(f"{where}: missing field {field!r}")
    a = np.asarray(d[field], dtype=np.float64)
    n = shape[0]
    if a.shape != tuple([n] + list(shape[1:])):
        raise GtsError(f"{where}: {field} has shape {a.shape}, expected {tuple([n] + list(shape[1:]))}")
    if not np.all(np.isfinite(a)):
        raise GtsError(f"{where}: {field} holds a non-finite number")
    return a


def convert(pkl):
    try:
        with open(pkl, "rb") as f:
            d = pickle.load(f, encoding="latin1")
    except Exception as e:  # a truncated or foreign file: say which, not a traceback
        raise GtsError(f"{pkl}: not a readable pickle ({type(e).__name__}: {e})")
    if not isinstance(d, dict):
        raise GtsError(f"{pkl}: holds a {type(d).__name__}, expected the dict of a NOCS result file")
    for field in FIELDS:
        if field not in d:
            raise GtsError(f"{pkl}: missing field {field!r}")
    fid = frame_id(d["image_path"], pkl)
    ids = np.asarray(d["gt_class_ids"]).reshape(-1)
    n = len(ids)
    boxes = array(d, "gt_bboxes", [n, 4], pkl)
    rts = array(d, "gt_RTs", [n, 4, 4], pkl)
    scales = array(d, "gt_scales", [n, 3], pkl)
    handles = array(d, "gt_handle_visibility", [n], pkl)
    objects = []
    for k in range(n):
        cid = int(ids[k])
        if cid < 1 or cid > 6:
            raise GtsError(f"{pkl}: object {k}: gt_class_ids {cid} is not a NOCS class 1..6")
        objects.append({
            "class_id": cid,
            "bbox": [int(round(v)) for v in boxes[k]],
            "sRT": [float(v) for v in rts[k].reshape(-1)],
            "scales": [float(v) for v in scales[k]],
            "handle_visible": bool(handles[k] != 0),
        })
    return fid, objects


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="the JSON file to write")
    ap.add_argument("paths", nargs="+", help="pickles, or folders holding results_*.pkl")
    a = ap.parse_args()
    try:
        frames, source = {}, {}
        for path in a.paths:
            for pkl in pickles_in(path):
                fid, objects = convert(pkl)
                if fid in frames:
                    raise GtsError(f"{pkl}: frame {fid} is also in {source[fid]}")
                frames[fid], source[fid] = objects, pkl
        out_dir = os.path.dirname(os.path.abspath(a.out))
        if not os.path.isdir(out_dir):
            raise GtsError(f"{a.out}: folder {out_dir} does not exist")
        fd, tmp = tempfile.mkstemp(dir=out_dir, prefix=".gts-", suffix=".tmp")
        try:
            with os.fdopen(fd, "w") as f:
                json.dump({"format": "dtf-nocs-gts", "version": 1, "frames": frames}, f, sort_keys=True)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, a.out)
        except BaseException:
            os.unlink(tmp)
            raise
        print(f"{a.out}: {len(frames)} frames, {sum(len(o) for o in frames.values())} objects")
    except GtsError as e:
        print(f"nocs_gts_to_json.py: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
