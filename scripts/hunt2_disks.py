#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Session-6 hunt: three (and two) DISK fingers through `cagekit query --radius R`.
Placements: disks touching P exactly at a vertex (centre = vertex + R u, u a rational unit
vector), touching an edge (edge point + R n for edges with a rational unit normal), those pushed
out by R/4, and free points. Every query line must get a verdict (missing verdicts = exit 1 /
error: are counted and printed); decided lines are compared with `check` (--budget CHECK).
usage: hunt2_disks.py [SEED] [LINES_PER_SHAPE] [QUERY_BUDGET] [CHECK_BUDGET] [NFINGERS]
With HUNT2_BASELINE=BIN every batch is also queried with that (older) binary on the same lines:
its missing verdicts, the lines only one of them answers, verdict changes between them (must be
none) and both query times are printed (before/after side by side in one run)."""
import random, sys
import hunt2_lib
from fractions import Fraction as F
from hunt2_lib import *

SHAPES = {
    "tri": [(0, 0), (4, 0), (0, 3)],
    "T": [(0, 0), (6, 0), (6, 1), (3.5, 1), (3.5, 5), (2.5, 5), (2.5, 1), (0, 1)],
    "U": [(0, 0), (6, 0), (6, 5), (5, 5), (5, 1), (1, 1), (1, 5), (0, 5)],
    "C": [(0, 0), (6, 0), (6, 6), (4, 6), (4, 5), (5, 5), (5, 1), (1, 1), (1, 5), (2, 5), (2, 6), (0, 6)],
    "hourglass": [(0, 0), (6, 0), (6, 3), (4, 4.5), (6, 6), (6, 9), (0, 9), (0, 6), (2, 4.5), (0, 3)],
    "plus": [(1, 0), (2, 0), (2, 1), (3, 1), (3, 2), (2, 2), (2, 3), (1, 3), (1, 2), (0, 2), (0, 1), (1, 1)],
    "square": [(0, 0), (4, 0), (4, 4), (0, 4)],
    "rhomb": [(0, 0), (4, 3), (8, 0), (4, -3)],
    "octagon": [(1, 0), (2, 0), (3, 1), (3, 2), (2, 3), (1, 3), (0, 2), (0, 1)],
}

RADII = (F(1105, 2048), F(1105, 256))  # r u is dyadic for every u in UNITS (c in 1, 5, 13, 17)

def candidates(v, r, rng):
    n = len(v); out = []
    for i in range(n):
        for u in UNITS:
            for push in (0, F(1, 4)):
                c = (v[i][0] + (r + push * r) * u[0], v[i][1] + (r + push * r) * u[1])
                if F(float(c[0])) == c[0] and F(float(c[1])) == c[1] and admissible(c, v, r):
                    out.append(("vtx" if push == 0 else "vtx+", c))
        a, b = v[i], v[(i + 1) % n]
        dx, dy = b[0] - a[0], b[1] - a[1]
        for u in UNITS:
            if u[0] * dx + u[1] * dy == 0 and u[0] * dy - u[1] * dx > 0:  # outward normal (CCW P)
                for t in (F(1, 4), F(1, 2), F(3, 4)):
                    for push in (0, F(1, 4)):
                        c = (a[0] + t * dx + (r + push * r) * u[0], a[1] + t * dy + (r + push * r) * u[1])
                        if F(float(c[0])) == c[0] and F(float(c[1])) == c[1] and admissible(c, v, r):
                            out.append(("edge" if push == 0 else "edge+", c))
    xs = [p[0] for p in v]; ys = [p[1] for p in v]
    for _ in range(30):
        c = (F(rng.randint(int(min(xs)) - 12, int(max(xs)) + 12)),
             F(rng.randint(int(min(ys)) - 12, int(max(ys)) + 12)))
        if admissible(c, v, r): out.append(("free", c))
    return out

def main():
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    per = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    qb = sys.argv[3] if len(sys.argv) > 3 else "10"
    cb = sys.argv[4] if len(sys.argv) > 4 else "2"
    nf = int(sys.argv[5]) if len(sys.argv) > 5 else 3
    only = os.environ.get("HUNT2_SHAPES")
    rng = random.Random(seed)
    tot = dict(lines=0, missing=0, compared=0, disagree=0, caging=0)
    base = os.environ.get("HUNT2_BASELINE")
    if base:
        tot.update(base_missing=0, newly=0, lost=0, changed=0, base_secs=0.0, secs=0.0)
    for name, v0 in SHAPES.items():
        if only and name not in only.split(","): continue
        v = [(8 * F(x), 8 * F(y)) for x, y in v0]
        poly = write_json(v, name)
        for r in RADII:
            cand = candidates(v, r, rng)
            touch = [c for c in cand if c[0] in ("vtx", "edge")]
            lines = []
            for _ in range(per):
                fs = [rng.choice(touch if rng.random() < 0.7 else cand)[1] for _ in range(nf)]
                lines.append(line_of(fs))
            res, secs = run("query", poly, ["--radius", fmt(r), "--budget", qb], lines)
            if base:
                cur = hunt2_lib.BIN
                hunt2_lib.BIN = base
                bres, bsecs = run("query", poly, ["--radius", fmt(r), "--budget", qb], lines)
                hunt2_lib.BIN = cur
                bmiss = sum(1 for x in bres if x[1] not in ("caging", "not-caging"))
                newly = [x for x, y in zip(res, bres) if x[1] in ("caging", "not-caging") and y[1] not in ("caging", "not-caging")]
                lost = [x for x, y in zip(res, bres) if y[1] in ("caging", "not-caging") and x[1] not in ("caging", "not-caging")]
                changed = [x for x, y in zip(res, bres) if x[1] in ("caging", "not-caging") and y[1] in ("caging", "not-caging") and x[1] != y[1]]
                print(f"  baseline: {bmiss} without verdict, {bsecs:.1f} s; now {len(newly)} newly answered "
                      f"({sum(1 for x in newly if x[1] == 'not-caging')} not-caging), {len(lost)} lost, {len(changed)} changed, {secs:.1f} s", flush=True)
                for x in newly:
                    print(f"  [new] echo '{x[0]}' | cagekit query {poly} --radius {fmt(r)}   -> {x[1]}")
                for x in lost + changed:
                    print(f"  [BASELINE-DIFF] echo '{x[0]}' | cagekit query {poly} --radius {fmt(r)}")
                tot["base_missing"] += bmiss; tot["newly"] += len(newly); tot["lost"] += len(lost); tot["changed"] += len(changed)
                tot["base_secs"] += bsecs; tot["secs"] += secs
            miss = [x for x in res if x[1] not in ("caging", "not-caging")]
            dec = [x for x in res if x[1] in ("caging", "not-caging")]
            chk, _ = run("check", poly, ["--radius", fmt(r), "--budget", cb], [x[0] for x in dec]) if dec else ([], 0)
            dis = [(d, c) for d, c in zip(dec, chk) if c[1] in ("caging", "not-caging") and c[1] != d[1]]
            comp = sum(1 for c in chk if c[1] in ("caging", "not-caging"))
            print(f"{name} r={float(r)}: {len(lines)} lines, {len(miss)} without verdict, {comp} compared, "
                  f"{len(dis)} disagreements, {sum(1 for d in dec if d[1]=='caging')} caging, {secs:.1f} s", flush=True)
            for m in miss:
                print(f"  [missing] echo '{m[0]}' | cagekit query {poly} --radius {fmt(r)}   -> {m[1]} {m[2][:200]}")
            for d, c in dis:
                print(f"  [DISAGREE] echo '{d[0]}' | cagekit query {poly} --radius {fmt(r)}   query {d[1]} check {c[1]}")
            tot["lines"] += len(lines); tot["missing"] += len(miss); tot["compared"] += comp; tot["disagree"] += len(dis)
            tot["caging"] += sum(1 for d in dec if d[1] == "caging")
    print("TOTAL", tot)
    return 1 if tot["disagree"] or tot.get("changed") else 0

if __name__ == "__main__":
    sys.exit(main())
