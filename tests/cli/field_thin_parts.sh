#!/usr/bin/env bash
# `field_thin_parts.sh DTF`: the thin-structure measurement and the field commands' progress lines,
# through the real program on a small fresh instance set (one test instance per category).
# Prints the outputs (progress lines come on stderr); the ctest regexes check them.
set -euo pipefail
dtf="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$dtf" synth instances --out "$tmp/data" --split test --per-category 1 --seed 5 --threads 1 > /dev/null
"$dtf" field thin-parts --data "$tmp/data" --samples 2000 --res 64 128 --out "$tmp/thin.json" --threads 1 2>&1 | tr '\r' '\n'
# The JSON has one summary per extraction, each with every category and "all".
grep -c '"sparse-64"\|"sparse-128"' "$tmp/thin.json" > /dev/null && echo "json has both extractions"
"$dtf" field fit --points "$tmp/data/instances/test/mug_8000.ply" --category mug --out "$tmp/code.json" --threads 1 2>&1 | tr '\r' '\n'
