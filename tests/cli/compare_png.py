#!/usr/bin/env python3
"""`compare_png.py GOLDEN PICTURE`: a picture of a real program against its committed baseline,
with the tolerance of tests/render/golden_image.h (mean |difference| over pixels and channels at
most 1.0 of 255, at most 1% of pixels with a channel off by more than 16: another Mesa rounds
shading and moves glyph edges by a pixel). A missing baseline, or DTF_UPDATE_GOLDEN=1 with a
differing one, is written from the picture and the check still fails, so that nobody updates a
baseline without looking at it."""
import os
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
from png_read import read_png  # noqa: E402

MEAN_LIMIT, LARGE_LIMIT = 1.0, 0.01


def main():
    golden, picture = Path(sys.argv[1]), Path(sys.argv[2])
    if not picture.is_file():
        sys.exit(f"{picture}: the program wrote no picture")
    if not golden.is_file():
        shutil.copyfile(picture, golden)
        sys.exit(f"no baseline {golden}: wrote the current picture there; look at it and commit it")
    gw, gh, gc, grows = read_png(golden)
    pw, ph, pc, prows = read_png(picture)
    if (gw, gh) != (pw, ph):
        sys.exit(f"{picture}: {pw}x{ph}, the baseline {golden} is {gw}x{gh}")
    channels = min(gc, pc, 3)  # colour only: an alpha channel is compared by its own tests
    total, large = 0, 0
    for grow, prow in zip(grows, prows):
        for x in range(gw):
            g, p = x * gc, x * pc
            worst = 0
            for c in range(channels):
                d = abs(grow[g + c] - prow[p + c])
                total += d
                worst = max(worst, d)
            large += worst > 16
    mean, share = total / (gw * gh * channels), large / (gw * gh)
    print(f"{picture.name}: mean |difference| {mean:.3f} (at most {MEAN_LIMIT}), "
          f"pixels off by > 16: {100 * share:.2f}% (at most {100 * LARGE_LIMIT:.0f}%)")
    if mean > MEAN_LIMIT or share > LARGE_LIMIT:
        if os.environ.get("DTF_UPDATE_GOLDEN"):
            shutil.copyfile(picture, golden)
            print(f"baseline {golden} updated")
        sys.exit(f"{picture} differs from {golden}")


if __name__ == "__main__":
    main()
