#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Session-6 hunt: `cagekit query --structure FILE` (convex polygons, fixed base distance d) in
all six finger orders against the direct decision (`query` without the structure) and `check`.
Base pairs exactly d apart (directions with rational unit vectors, kept only where exact in
double), a on a vertex, on an edge or just outside; c on/near ∂P or free.
usage: hunt2_structure.py SEED LINES_PER_CASE CHECK_LINES"""
import itertools, json, random, subprocess, sys
from fractions import Fraction as F
from hunt2_lib import *

G = "/work/shared/data/shapes/glyphs/"
def exact(c): return F(float(c[0])) == c[0] and F(float(c[1])) == c[1]

def cases():
    out = [("square4", [(0, 0), (4, 0), (4, 4), (0, 4)], [2, 3, 4, 5]),
           ("rect6x2", [(0, 0), (6, 0), (6, 2), (0, 2)], [1, 2, 3, 5]),
           ("hexpar", [(0, 0), (4, 0), (6, 2), (6, 4), (2, 4), (0, 2)], [2, 3, 4, 5]),
           ("rhomb", [(0, 0), (4, 3), (8, 0), (4, -3)], [3, 5, 6]),
           ("tri345", [(0, 0), (4, 0), (0, 3)], [1, 2, 2.5]),
           ("pent", [(0, 0), (4, 0), (5, 3), (2, 5), (-1, 3)], [3, 4.5])]
    for g, ds in (("dejavusans_u25C6_uni25C6_n4", [30, 50]), ("dejavusans-bold_u0049_I_n4", [20, 40]),
                  ("dejavusans_u25CF_H18533_n24", [30, 60]), ("dejavusans_u25E2_uni25E2_n3", [30, 50])):
        v = load(G + g + ".json")
        out.append((g, v, ds))
    return out

def main():
    seed, per, ncheck = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
    rng = random.Random(seed)
    tot = dict(lines=0, structure=0, mismatch=0, missing=0, compared=0, disagree=0, caging=0, refused=0)
    for name, v0, ds in cases():
        v = [(F(x), F(y)) for x, y in v0]
        poly = write_json(v, name)
        n = len(v)
        near = []
        for i in range(n):
            a, b = v[i], v[(i + 1) % n]
            near.append(a)
            for t in (F(1, 4), F(1, 2), F(3, 4), F(1, 3)):
                q = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
                if exact(q) and dist2(q, v) == 0: near.append(q)
            ex, ey = float(b[0] - a[0]), float(b[1] - a[1]); L = (ex * ex + ey * ey) ** 0.5
            for e in (1 / 256, 1 / 8):
                q = (F(float(a[0]) + 0.5 * ex + e * ey / L), F(float(a[1]) + 0.5 * ey - e * ex / L))
                if admissible(q, v, 0): near.append(q)
        xs = [float(p[0]) for p in v]; ys = [float(p[1]) for p in v]
        free = []
        while len(free) < 40:
            q = (F(rng.uniform(min(xs) - 3, max(xs) + 3)), F(rng.uniform(min(ys) - 3, max(ys) + 3)))
            if admissible(q, v, 0): free.append(q)
        for d in ds:
            st = os.path.join(TMP, f"{name}-{d}.cks.json")
            pre = subprocess.run([BIN, "preprocess", poly, "--distance", fmt(d), "-o", st], capture_output=True, text=True)
            if pre.returncode != 0:
                print(f"{name} d={d}: preprocess refused: {pre.stderr.strip()[:200]}"); tot["refused"] += 1; continue
            trip = []
            tries = 0
            while len(trip) < per and tries < 100 * per:
                tries += 1
                a = rng.choice(near)
                u = rng.choice(UNITS)
                b = (a[0] + F(d) * u[0], a[1] + F(d) * u[1])
                if not exact(b) or not admissible(b, v, 0): continue
                cx = sum(p[0] for p in v) / n; cy = sum(p[1] for p in v) / n
                side = lambda q: (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])
                opp = [q for q in near if side(q) * side((cx, cy)) > 0]
                c = rng.choice(opp if opp and rng.random() < 0.7 else near if rng.random() < 0.6 else free)
                trip.append((a, b, c))
            lines, base = [], []
            for t in trip:
                for p in itertools.permutations(range(3)):
                    lines.append(line_of([t[i] for i in p])); base.append(line_of(t))
            direct, _ = run("query", poly, [], lines)
            withs, _ = run("query", poly, ["--structure", st, "--json"], lines)
            dv = [x[1] for x in direct]
            ns = 0
            for (l, o, e), (l2, o2, e2) in zip(direct, withs):
                tot["lines"] += 1
                if o not in ("caging", "not-caging") or o2 is None:
                    tot["missing"] += 1; print(f"  [missing] {l}: {o} {e[:150]} / {o2} {e2[:150]}"); continue
                j = json.loads(o2); vv = j["verdict"]
                ns += j.get("method") == "structure"
                tot["caging"] += o == "caging"
                if vv != o:
                    tot["mismatch"] += 1
                    print(f"  [STRUCTURE] echo '{l}' | cagekit query {poly} --structure {st} --json -> {o2}; direct {o}")
            tot["structure"] += ns
            # direct verdicts differ between orders?
            for k in range(0, len(dv), 6):
                if len(set(dv[k:k + 6])) > 1:
                    tot["mismatch"] += 1; print(f"  [PERM direct] {lines[k]}: {dv[k:k+6]} | cagekit query {poly}")
            idx = [i for i in range(0, len(dv), 6) if dv[i] == "caging"][: ncheck // 2]
            idx += [i for i in range(0, len(dv), 6) if dv[i] == "not-caging"][: ncheck - len(idx)]
            chk, _ = run("check", poly, ["--budget", "0.5"], [lines[i] for i in idx])
            for i, (l, c, _) in zip(idx, chk):
                if c in ("caging", "not-caging"):
                    tot["compared"] += 1
                    if c != dv[i]:
                        tot["disagree"] += 1; print(f"  [DISAGREE] echo '{l}' | cagekit query {poly} -> {dv[i]}, check {c}")
            print(f"{name} d={d}: {len(lines)} lines ({ns} by the structure)  {tot}", flush=True)
    print("TOTAL", tot)
    return 1 if tot["mismatch"] or tot["disagree"] or tot["missing"] else 0

if __name__ == "__main__":
    sys.exit(main())
