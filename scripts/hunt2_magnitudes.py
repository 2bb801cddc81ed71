#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Session-6 hunt: coordinates of very different magnitudes. Dyadic hand shapes and their point
finger lines (two and three fingers; vertices, edge points, collinear points, near and free
points) are re-queried after exact translations by 2^k (k = 20, 30, 40) and exact scalings by
2^k (k = -40, 40), and on shapes with a tiny feature next to a huge one.
usage: hunt2_magnitudes.py SEED LINES"""
import random, sys
from fractions import Fraction as F
from hunt2_lib import *
from hunt2_disks import SHAPES
from hunt2_points import candidates

def exact(c): return F(float(c[0])) == c[0] and F(float(c[1])) == c[1]

def main():
    seed, nl = int(sys.argv[1]), int(sys.argv[2])
    rng = random.Random(seed)
    tot = dict(lines=0, missing=0, inv=0, mismatch=0, refused=0)
    shapes = dict(SHAPES)
    # a big square with a tiny slot (width 2^-20) cut into its top, and a long thin bar
    e = F(1, 2**20)
    shapes["slot"] = [(0, 0), (1024, 0), (1024, 1024), (512 + e, 1024), (512 + e, 512), (512 - e, 512), (512 - e, 1024), (0, 1024)]
    shapes["needleU"] = [(0, 0), (2**20, 0), (2**20, 3), (2**20 - 1, 3), (2**20 - 1, 1), (1, 1), (1, 3), (0, 3)]
    for name, v0 in shapes.items():
        v = [(F(x), F(y)) for x, y in v0]
        poly = write_json(v, name)
        cand = [c for k, c in candidates(v, rng) if exact(c)]
        lines = [[rng.choice(cand) for _ in range(2 if i % 2 == 0 else 3)] for i in range(nl)]
        res, _ = run("query", poly, [], [line_of(f) for f in lines])
        miss = [r for r in res if r[1] not in ("caging", "not-caging")]
        tot["lines"] += len(res); tot["missing"] += len(miss)
        for m in miss: print(f"  [missing] echo '{m[0]}' | cagekit query {poly} -> {m[1]} {m[2][:200]}")
        for tn, fm in ((f"t2^20", lambda p: (p[0] + 2**20, p[1] - 2**20)), ("t2^30", lambda p: (p[0] + 2**30, p[1] + 2**30)),
                       ("t2^40", lambda p: (p[0] - 2**40, p[1] + 2**40)), ("s2^-40", lambda p: (p[0] / 2**40, p[1] / 2**40)),
                       ("s2^40", lambda p: (p[0] * 2**40, p[1] * 2**40))):
            tv = [fm(p) for p in v]
            if not all(exact(p) for p in tv): continue
            tl = [[fm(p) for p in f] for f in lines]
            keep = [i for i, f in enumerate(tl) if all(exact(p) for p in f)]
            tpoly = write_json(tv, name + tn)
            tres, _ = run("query", tpoly, [], [line_of(tl[i]) for i in keep])
            for i, (l2, o2, e2) in zip(keep, tres):
                o = res[i][1]
                if o not in ("caging", "not-caging"): continue
                if o2 not in ("caging", "not-caging"):
                    tot["refused"] += 1
                    if tot["refused"] < 20: print(f"  [no verdict {tn}] echo '{l2}' | cagekit query {tpoly} -> {o2} {e2[:200]}")
                    continue
                tot["inv"] += 1
                if o2 != o:
                    tot["mismatch"] += 1
                    print(f"  [INVARIANCE {tn}] echo '{res[i][0]}' | cagekit query {poly} -> {o}; echo '{l2}' | cagekit query {tpoly} -> {o2}")
        print(name, tot, flush=True)
    print("TOTAL", tot)
    return 1 if tot["mismatch"] else 0

if __name__ == "__main__":
    sys.exit(main())
