#!/usr/bin/env bash
# `dtf prepare scans` and `dtf synth --scans` end to end: a mug (a template mesh of the shipped
# field turned to z up in centimetres, plain Kd) and a textured clutter board (a demo frame's
# colour image as its texture) become DIR/<name>.ply and index.json; scenes made with them hold
# the mug scan in gt.json with its name, class and extents, and the board in the mask with class 0
# in meta.txt and no pose; the same seed gives the same bytes.
# usage: prepare_scans.sh DTF WORK PYTHON3 TEXTURE_PNG
set -euo pipefail
dtf=$1 work=$2 python=$3 texture=$4
rm -rf "$work" && mkdir -p "$work/src/mug" "$work/src/board"
"$dtf" field mesh --category mug --res 32 --out "$work/mug_y_up.obj" --threads 1 > /dev/null
# y up -> z up and the handle from +x to -x: (x, y, z) -> (-x, z, y), a rotation (det +1), so the
# faces stay as they are; in centimetres (x 10).
awk '$1 == "v" { printf "v %s %s %s\n", -10 * $2, 10 * $4, 10 * $3; next } { print }' \
  "$work/mug_y_up.obj" > "$work/src/mug/textured.obj"
sed -i '1i mtllib textured.mtl\nusemtl m' "$work/src/mug/textured.obj"
printf 'newmtl m\nKd 0.7 0.2 0.1\n' > "$work/src/mug/textured.mtl"
cp "$texture" "$work/src/board/texture.png"
cat > "$work/src/board/textured.obj" <<OBJ
mtllib textured.mtl
v -0.1 -0.07 0
v 0.1 -0.07 0
v 0.1 0.07 0
v -0.1 0.07 0
v -0.1 -0.07 0.01
v 0.1 -0.07 0.01
v 0.1 0.07 0.01
v -0.1 0.07 0.01
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl b
f 1/1 3/3 2/2
f 1/1 4/4 3/3
f 5/1 6/2 7/3
f 5/1 7/3 8/4
f 1/1 2/2 6/2
f 1/1 6/2 5/1
f 2/2 3/3 7/3
f 2/2 7/3 6/2
f 3/3 4/4 8/4
f 3/3 8/4 7/3
f 4/4 1/1 5/1
f 4/4 5/1 8/4
OBJ
printf 'newmtl b\nKd 0.5 0.5 0.5\nmap_Kd texture.png\n' > "$work/src/board/textured.mtl"
cat > "$work/src/list.json" <<JSON
{"meshes": [
  {"name": "mug_scan", "file": "mug/textured.obj", "category": "mug", "up": "+z", "front": "-x", "units_per_metre": 100},
  {"name": "board_scan", "file": "board/textured.obj", "category": "distractor", "up": "+z"},
  {"name": "bowl_gone", "file": "no_such.obj", "category": "bowl", "up": "+z"}
]}
JSON
out=$("$dtf" prepare scans --list "$work/src/list.json" --out "$work/scans" --faces 400 2>"$work/err.txt")
echo "$out"
grep -q "skipped bowl_gone: .*no_such.obj" "$work/err.txt" || { echo "the missing scan is not named"; cat "$work/err.txt"; exit 1; }
echo "$out" | grep -q "2 scans prepared, 1 skipped" || { echo "wrong counts"; exit 1; }
echo "$out" | grep -q "board_scan (distractor, train): 12 -> 12 triangles.*texture baked" || { echo "board not baked"; exit 1; }
[ -s "$work/scans/mug_scan.ply" ] && [ -s "$work/scans/board_scan.ply" ] || { echo "no .ply"; exit 1; }
head -c 200 "$work/scans/mug_scan.ply" | grep -q "property uchar red" || { echo "no vertex colours in the PLY"; exit 1; }
# The field's path reads the prepared PLY as it reads an OBJ (canonical already: y up, handle +x).
printf '{"meshes": [{"name": "mug_scan", "file": "mug_scan.ply", "category": "mug", "up": "+y", "front": "+x"}]}\n' \
  > "$work/scans_as_meshes.json"
"$dtf" prepare meshes --list "$work/scans_as_meshes.json" --base "$work/scans" --out "$work/meshes" --threads 1 |
  grep -q "1 meshes prepared, 0 skipped" || { echo "prepare meshes does not read the scan PLY"; exit 1; }
# Synth with every category slot that can take a scan taking one; twice for determinism.
for run in a b; do
  "$dtf" synth --out "$work/set_$run" --split train --scenes 30 --per-category 1 --seed 5 --mesh-resolution 24 \
    --scene-mesh-resolution 24 --threads 1 --scans "$work/scans" --scan-share 1 > "$work/synth_$run.txt" 2>&1 ||
    { echo "synth failed"; cat "$work/synth_$run.txt"; exit 1; }
done
diff -r "$work/set_a/scenes" "$work/set_b/scenes" > /dev/null || { echo "not deterministic per seed"; exit 1; }
# The scan is an instance of the data set (pose training and evaluation read it by name); the
# clutter is not.
[ -s "$work/set_a/instances/train/mug_scan.ply" ] && [ -s "$work/set_a/instances/train/mug_scan.sdf" ] ||
  { echo "the mug scan is not in instances/train"; exit 1; }
grep -q '"name": "mug_scan"' "$work/set_a/instances/index.json" || { echo "mug_scan not in instances/index.json"; exit 1; }
[ ! -e "$work/set_a/instances/train/board_scan.ply" ] || { echo "clutter written as an instance"; exit 1; }
"$python" - "$work/set_a/scenes/train" "$work/scans/index.json" <<'PY'
import glob, json, sys, zlib, struct
import numpy as np
folder, index = sys.argv[1], json.load(open(sys.argv[2]))
mug = [s for s in index["scans"] if s["name"] == "mug_scan"][0]

def mask(path):  # 8-bit grey, non-interlaced PNG
    data = open(path, "rb").read()
    w, h = struct.unpack(">II", data[16:24])
    idat, pos = b"", 8
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"IDAT": idat += data[pos + 8:pos + 8 + n]
        pos += 12 + n
    raw = np.frombuffer(zlib.decompress(idat), np.uint8).reshape(h, w + 1).astype(np.int32)
    out = np.zeros((h, w), np.int32)
    for y in range(h):
        f, line, prev = raw[y, 0], raw[y, 1:], out[y - 1] if y else np.zeros(w, np.int32)
        if f == 0: out[y] = line
        elif f == 2: out[y] = (line + prev) & 255
        else:
            row = np.zeros(w, np.int32)
            for x in range(w):
                a = row[x - 1] if x else 0
                b, c = prev[x], prev[x - 1] if x else 0
                if f == 1: p = a
                elif f == 3: p = (a + b) // 2
                else:
                    pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                    p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                row[x] = (line[x] + p) & 255
            out[y] = row
    return out

mugs = boards = 0
for meta_file in sorted(glob.glob(folder + "/*_meta.txt")):
    prefix = meta_file[:-len("_meta.txt")]
    meta = [l.split() for l in open(meta_file) if l.strip()]
    gt = {o["instance_id"]: o for o in json.load(open(prefix + "_gt.json"))["objects"]}
    for iid, cls, name in ((int(a), int(b), c) for a, b, c in meta):
        if name == "board_scan":
            assert cls == 0, meta_file
            assert iid not in gt, "a distractor scan with pose ground truth in " + meta_file
            boards += int((mask(prefix + "_mask.png") == iid).sum() > 0)
        if name == "mug_scan" and iid in gt:
            o = gt[iid]
            assert cls == 6 and o["category"] == "mug" and o["model"] == "mug_scan", o
            assert all(abs(a - b) < 1e-4 for a, b in zip(o["size"], mug["extents_m"])), (o["size"], mug["extents_m"])
            mugs += 1
        if name.startswith("mug_") and name != "mug_scan":
            raise SystemExit("a procedural mug at scan share 1: " + meta_file)
assert mugs > 0, "no mug scan in any gt.json"
assert boards > 0, "no board scan in any mask"
print("mug scans in gt.json:", mugs, "board scans in masks:", boards)
PY
echo "prepare-scans-ok"
