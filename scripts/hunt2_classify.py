#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Session-6 hunt: for lines without a verdict (a file of "ax ay bx by cx cy SHAPE-k.json r=R" rows, as
printed by hunt2_disks.py after stripping), the best first-order clearance min_j v.u_j of a translation
of the hand over 3600 directions (u_j: contact directions of fingers within R of an edge). Negative:
no translation lifts the hand off; an escape must start with a rotation (or the hand cages)."""
import os, sys, math
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hunt2_disks import SHAPES
from fractions import Fraction as F
from hunt2_lib import seg_d2
def contacts(v, fs, r):
    u = []
    n = len(v)
    for q in fs:
        for i in range(n):
            a, b = v[i], v[(i+1)%n]
            d2 = seg_d2(q, a, b)
            if d2 <= r*r*(1+F(1,10**6)):
                # nearest point
                ax, ay = map(float, a); bx, by = map(float, b); qx, qy = map(float, q)
                ex, ey = bx-ax, by-ay; t = max(0, min(1, ((qx-ax)*ex+(qy-ay)*ey)/(ex*ex+ey*ey)))
                px, py = ax+t*ex, ay+t*ey; dx, dy = qx-px, qy-py; L = math.hypot(dx, dy)
                u.append((dx/L, dy/L))
    return u
for l in open(sys.argv[1]):
    parts = l.split()
    nums = [F(float(x)) for x in parts[:6]]; shape = parts[6].split('-')[0]; r = F(float(parts[7][2:]))
    v = [(8*F(x), 8*F(y)) for x, y in SHAPES[shape]]
    fs = [(nums[0], nums[1]), (nums[2], nums[3]), (nums[4], nums[5])]
    u = contacts(v, fs, r)
    best = max(min(math.cos(k*math.pi/1800)*a + math.sin(k*math.pi/1800)*b for a, b in u) for k in range(3600))
    print(f"{shape:10s} r={float(r):6.3f} contacts={len(u)} best_translation_margin={best:+.3f}")
