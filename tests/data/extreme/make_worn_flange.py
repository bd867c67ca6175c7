#!/usr/bin/env python3
"""Writes s1002_flange_worn.csv: S1002 with its active flange flank worn back, past the UIC 510-2
reprofiling limit qR >= 6.5 mm (about qR 5 mm, Sd 27 mm). Material is only removed: on the flank
side of the flange tip each point moves toward the flange back by d(z), 0 at the tip (z = 28 mm),
growing linearly to 5.8 mm at the qR/Sd height (z = 10 mm) and back to 0 at the flange root (z = 3 mm).

usage: make_worn_flange.py S1002.csv OUT.csv   (S1002.csv from `railwear profile gen s1002 --step 0.5`)
"""
import sys

src, out = sys.argv[1], sys.argv[2]
pts = [tuple(map(float, l.split(","))) for l in open(src) if l[0] not in "#y"]
zt = max(z for _, z in pts)
yt = next(y for y, z in pts if z == zt)


def d(z):
    if z >= 10.0:
        return 5.8 * (zt - z) / (zt - 10.0)
    if z >= 3.0:
        return 5.8 * (z - 3.0) / 7.0
    return 0.0


new = [(y - d(z), z) if y > yt else (y, z) for y, z in pts]
for (y0, _), (y1, _) in zip(new, new[1:]):
    assert y1 > y0 or y0 < yt, "the worn flank folds back"
with open(out, "w") as f:
    f.write("# S1002 (railwear profile gen s1002 --step 0.5) with the flange flank worn back past qR 6.5 mm,\n")
    f.write("# written by tests/data/extreme/make_worn_flange.py; canonical frame, mm\n")
    f.write("y_mm,z_mm\n")
    for y, z in new:
        f.write("%.6f,%.6f\n" % (y, z))
