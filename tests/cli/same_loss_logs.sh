#!/bin/bash
# same_loss_logs.sh A.csv B.csv COLUMNS RELATIVE [ABSOLUTE]
# Two loss logs (CSV with a header) agree: the same number of rows, and in each of the 1-based
# COLUMNS (comma-separated, e.g. 2,3) |a - b| <= RELATIVE * max(|a|, |b|) + ABSOLUTE (default 0).
# Prints the largest relative difference seen; exits 1 naming the first cell that is off.
set -e
a=$1 b=$2 columns=$3 rel=$4 abs=${5:-0}
for f in "$a" "$b"; do
  if [ ! -s "$f" ]; then echo "$f: no loss log" >&2; exit 1; fi
done
if [ "$(wc -l < "$a")" -ne "$(wc -l < "$b")" ]; then
  echo "$a has $(wc -l < "$a") lines, $b $(wc -l < "$b")" >&2
  exit 1
fi
paste -d, "$a" "$b" | awk -F, -v cols="$columns" -v rel="$rel" -v abs="$abs" -v A="$a" '
  BEGIN { n = split(cols, c, ","); worst = 0 }
  NR == 1 { half = NF / 2; next }
  {
    for (i = 1; i <= n; ++i) {
      x = $(c[i]); y = $(c[i] + half)
      d = x - y; if (d < 0) d = -d
      m = (x < 0 ? -x : x); my = (y < 0 ? -y : y); if (my > m) m = my
      if (m > 0 && d / m > worst) worst = d / m
      if (d > rel * m + abs) {
        printf "%s line %d column %d: %s against %s (relative %.3g, allowed %s + %s)\n", A, NR, c[i], x, y, (m > 0 ? d / m : 0), rel, abs > "/dev/stderr"
        bad = 1; exit 1
      }
    }
  }
  END { if (!bad) printf "loss logs agree: largest relative difference %.3g over %d rows\n", worst, NR - 1; exit bad }'
