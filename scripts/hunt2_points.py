#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Session-6 hunt: POINT fingers (two and three) through `cagekit query` on given polygon files
(countries with hundreds/thousands of vertices, glyphs), placements on vertices, exact edge
points, on the extensions of edges (collinear), just outside, and free. Compared under exact
maps (rot90, mirror, 2^k scalings, reversed orientation, another start vertex, split edges,
finger permutations) and with `check` where it decides.
usage: hunt2_points.py SEED LINES CHECK_LINES CHECK_BUDGET FILE..."""
import itertools, random, sys
from fractions import Fraction as F
from hunt2_lib import *

def exact(c):
    return F(float(c[0])) == c[0] and F(float(c[1])) == c[1]

def candidates(v, rng):
    n = len(v); out = []
    xs = [p[0] for p in v]; ys = [p[1] for p in v]
    diag = float(max(max(xs) - min(xs), max(ys) - min(ys)))
    for i in range(n):
        a, b, z = v[i - 1], v[i], v[(i + 1) % n]
        out.append(("vtx", b))
        m = ((b[0] + z[0]) / 2, (b[1] + z[1]) / 2)
        if exact(m) and dist2(m, v) == 0: out.append(("edge", m))
        for k in (1, 4):  # on the line of edge (a, b) beyond b
            e = (b[0] + (b[0] - a[0]) / 2**k, b[1] + (b[1] - a[1]) / 2**k)
            if exact(e) and admissible(e, v, 0): out.append(("coll", e))
        dx, dy = z[0] - b[0], z[1] - b[1]
        for eps in (1e-3, 1e-6):
            L = (float(dx) ** 2 + float(dy) ** 2) ** 0.5
            c = (F(float(m[0]) + eps * diag * float(dy) / L), F(float(m[1]) - eps * diag * float(dx) / L))
            if admissible(c, v, 0): out.append(("near", c))
    for _ in range(200):
        c = (F(rng.uniform(float(min(xs)) - 0.2 * diag, float(max(xs)) + 0.2 * diag)),
             F(rng.uniform(float(min(ys)) - 0.2 * diag, float(max(ys)) + 0.2 * diag)))
        if admissible(c, v, 0): out.append(("free", c))
    return out

def transforms(v):
    """(name, new vertices, finger map) -- all exact in double"""
    n = len(v)
    T = [("rot90", [(-y, x) for x, y in v], lambda p: (-p[1], p[0])),
         ("mirror", [(-x, y) for x, y in v], lambda p: (-p[0], p[1])),
         ("scale2^-7", [(x / 128, y / 128) for x, y in v], lambda p: (p[0] / 128, p[1] / 128)),
         ("scale2^9", [(x * 512, y * 512) for x, y in v], lambda p: (p[0] * 512, p[1] * 512)),
         ("reversed", v[::-1], lambda p: p),
         ("start", v[n // 3:] + v[:n // 3], lambda p: p)]
    # split every edge whose exact midpoint is a double
    s = []
    for i in range(n):
        a, b = v[i], v[(i + 1) % n]
        s.append(a)
        m = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        if exact(m): s.append(m)
    if len(s) > n: T.append(("split", s, lambda p: p))
    return T

def main():
    seed, nl, ncheck, cb = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    rng = random.Random(seed)
    tot = dict(lines=0, missing=0, inv=0, inv_mismatch=0, compared=0, disagree=0, caging=0)
    for path in sys.argv[5:]:
        v = load(path)
        name = os.path.basename(path).replace(".json", "")
        poly = write_json(v, name)
        cand = candidates(v, rng)
        kinds = {}
        for k, c in cand: kinds.setdefault(k, []).append(c)
        lines = []
        for i in range(nl):
            nf = 2 if i % 2 == 0 else 3
            fs = []
            for _ in range(nf):
                k = rng.choice(list(kinds))
                fs.append(rng.choice(kinds[k]))
            if nf == 2 and rng.random() < 0.5:  # two fingers near each other (local pinches)
                j = rng.randrange(len(v)); fs = [v[j], v[(j + rng.randint(2, 6)) % len(v)]]
            lines.append(fs)
        texts = [line_of(fs) for fs in lines]
        res, secs = run("query", poly, [], texts)
        verd = [r[1] for r in res]
        miss = [r for r in res if r[1] not in ("caging", "not-caging")]
        ncag = verd.count("caging")
        print(f"{name}: {len(texts)} lines, {ncag} caging, {len(miss)} without verdict, {secs:.1f} s", flush=True)
        for m in miss: print(f"  [missing] echo '{m[0]}' | cagekit query {poly} -> {m[1]} {m[2][:300]}")
        tot["lines"] += len(texts); tot["missing"] += len(miss); tot["caging"] += ncag
        # invariance
        for tn, tv, tf in transforms(v):
            tpoly = write_json(tv, name + "-" + tn)
            tl = [line_of([tf(p) for p in fs]) for fs in lines]
            tres, _ = run("query", tpoly, [], tl)
            for (l, o, _), (l2, o2, e2) in zip(res, tres):
                if o in ("caging", "not-caging"):
                    tot["inv"] += 1
                    if o2 != o:
                        tot["inv_mismatch"] += 1
                        print(f"  [INVARIANCE {tn}] echo '{l}' | cagekit query {poly} -> {o}; echo '{l2}' | cagekit query {tpoly} -> {o2} {e2[:200]}")
        # permutations
        pl, orig = [], []
        for fs, o in zip(lines, verd):
            if o not in ("caging", "not-caging"): continue
            for perm in itertools.permutations(range(len(fs))):
                if list(perm) == list(range(len(fs))): continue
                pl.append(line_of([fs[i] for i in perm])); orig.append((line_of(fs), o))
        pres, _ = run("query", poly, [], pl)
        for (l, o), (l2, o2, e2) in zip(orig, pres):
            tot["inv"] += 1
            if o2 != o:
                tot["inv_mismatch"] += 1
                print(f"  [INVARIANCE perm] echo '{l}' -> {o}; echo '{l2}' | cagekit query {poly} -> {o2} {e2[:200]}")
        # check: every caging line plus a sample
        idx = [i for i, o in enumerate(verd) if o == "caging"][: ncheck // 2]
        rest = [i for i, o in enumerate(verd) if o == "not-caging"]
        rng.shuffle(rest); idx += rest[: ncheck - len(idx)]
        if idx:
            cres, _ = run("check", poly, ["--budget", cb], [texts[i] for i in idx])
            for i, (l, c, _) in zip(idx, cres):
                if c in ("caging", "not-caging"):
                    tot["compared"] += 1
                    if c != verd[i]:
                        tot["disagree"] += 1
                        print(f"  [DISAGREE] echo '{l}' | cagekit query {poly} -> {verd[i]}, check {c}")
        print("  so far", tot, flush=True)
    print("TOTAL", tot)
    return 1 if tot["disagree"] or tot["inv_mismatch"] else 0

if __name__ == "__main__":
    sys.exit(main())
