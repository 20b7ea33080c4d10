#!/usr/bin/env bash
# `dtf prepare meshes` end to end: a template mesh of the shipped field, written as an OBJ and
# turned to z up in the file (as scans come), a list naming it plus one missing file, the prepared
# instance in index.json with the size the file has, and the field's shape benchmark on it.
# usage: prepare_meshes.sh DTF WORK
set -euo pipefail
dtf=$1 work=$2
rm -rf "$work" && mkdir -p "$work/scans"
"$dtf" field mesh --category mug --res 32 --out "$work/mug_y_up.obj" --threads 1 > /dev/null
# y up -> z up: (x, y, z) -> (x, -z, y), a quarter turn about x; faces unchanged.
awk '$1 == "v" { printf "v %s %s %s\n", $2, -$4, $3; next } { print }' "$work/mug_y_up.obj" > "$work/scans/mug.obj"
cat > "$work/scans/list.json" <<JSON
{"meshes": [
  {"name": "mug_scan", "file": "mug.obj", "category": "mug", "up": "+z", "front": "+x", "units_per_metre": 10},
  {"name": "bowl_gone", "file": "no_such.obj", "category": "bowl", "up": "+z"}
]}
JSON
out=$("$dtf" prepare meshes --list "$work/scans/list.json" --out "$work/set" --threads 1 2>"$work/err.txt")
echo "$out"
grep -q "skipped bowl_gone: .*no_such.obj" "$work/err.txt" || { echo "the missing mesh is not named"; cat "$work/err.txt"; exit 1; }
echo "$out" | grep -q "1 meshes prepared, 1 skipped" || { echo "wrong counts"; exit 1; }
index="$work/set/instances/index.json"
grep -q '"source": "mesh"' "$index" || { echo "no mesh instance in $index"; exit 1; }
[ -s "$work/set/instances/test/mug_scan.sdf" ] && [ -s "$work/set/instances/test/mug_scan.ply" ] || { echo "no .sdf/.ply"; exit 1; }
# The metric scale is the file's own box diagonal at 10 units per metre.
expected=$(awk '$1 == "v" { for (i = 2; i <= 4; ++i) { if (!(i in lo) || $i < lo[i]) lo[i] = $i; if (!(i in hi) || $i > hi[i]) hi[i] = $i } }
  END { d = 0; for (i = 2; i <= 4; ++i) d += (hi[i] - lo[i]) ^ 2; printf "%.6f", sqrt(d) / 10 }' "$work/scans/mug.obj")
scale=$(sed -n 's/.*"metric_scale": *\([0-9.e+-]*\).*/\1/p' "$index" | head -1)
awk -v s="$scale" -v e="$expected" 'BEGIN { exit !(s > 0.999 * e && s < 1.001 * e) }' ||
  { echo "metric_scale $scale, expected $expected"; exit 1; }
"$dtf" field eval --data "$work/set" --split test --from partial --res 16 --out "$work/field.json" --threads 1 > "$work/eval.txt" 2>&1 ||
  { echo "field eval on the prepared mesh failed"; cat "$work/eval.txt"; exit 1; }
grep -q "dense_chamfer_x1e3" "$work/eval.txt" || { echo "no Chamfer table"; exit 1; }
echo "prepare-meshes-ok"
