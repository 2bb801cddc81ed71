#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cross-check `cagekit query --radius R` (disk-finger sandwich) against `cagekit check --radius R`
(the certifying search: its definite verdicts are proofs) on many placements.

Placements per polygon and radius: pairs and triples of disks just off the boundary (random edge,
random parameter, pushed out along the normal by R plus a clearance from 0 to 2R), pairs stepped
along the line through both fingers to 0.9 .. 1.1 times the critical distance reported by
`query --json` (both sides, down to 1e-3 relative), and exactly touching disks (distance exactly R,
verified in rationals) at axis-parallel edges and at vertices along an axis.

Polygons: shared glyphs and countries (/work/shared/data/shapes), the examples, and synthetic
slots / necks / channels whose width is near 2R (holes of P ⊕ D_R).

Any line where check is decisive (caging / not-caging) and query says the opposite is a
disagreement; it is printed with the polygon, R and the line, and the script exits 1.

Usage: scripts/disk_xval.py [--bin build/bin/cagekit] [--seed 1] [--glyphs 12] [--countries 3]
                            [--budget 1.5] [--per 14] [--quick]
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile
from fractions import Fraction as F

TOUCHING = set()  # lines with an exactly touching finger
SHAPES = os.environ.get("CAGEKIT_SHAPES", "/work/shared/data/shapes")


def load(path):
    with open(path) as fh:
        return [tuple(map(float, v)) for v in json.load(fh)["vertices"]]


def area2(P):
    return sum(P[i][0] * P[(i + 1) % len(P)][1] - P[(i + 1) % len(P)][0] * P[i][1] for i in range(len(P)))


def ccw(P):
    return P if area2(P) > 0 else P[::-1]


def seg_d2(p, a, b):
    """Squared distance point-segment in floats."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    L = dx * dx + dy * dy
    t = 0.0 if L == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L))
    qx, qy = a[0] + t * dx - p[0], a[1] + t * dy - p[1]
    return qx * qx + qy * qy


def seg_d2_exact(p, a, b):
    px, py, ax, ay, bx, by = map(F, (p[0], p[1], a[0], a[1], b[0], b[1]))
    dx, dy = bx - ax, by - ay
    L = dx * dx + dy * dy
    t = ((px - ax) * dx + (py - ay) * dy) / L
    t = max(F(0), min(F(1), t))
    qx, qy = ax + t * dx - px, ay + t * dy - py
    return qx * qx + qy * qy


def inside(p, P):
    c = False
    n = len(P)
    for i in range(n):
        a, b = P[i], P[(i + 1) % n]
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x > p[0]:
                c = not c
    return c


def admissible(p, P, R):
    if inside(p, P):
        return False
    return min(seg_d2(p, P[i], P[(i + 1) % len(P)]) for i in range(len(P))) >= R * R * (1 + 1e-12)


def touching_exact(p, P, R):
    """Exactly at distance R from P (and outside): verified in rationals."""
    if inside(p, P):
        return False
    d2 = min(seg_d2_exact(p, P[i], P[(i + 1) % len(P)]) for i in range(len(P)))
    return d2 == F(R) * F(R)


def off_boundary(P, R, rng, clearance):
    n = len(P)
    i = rng.randrange(n)
    a, b = P[i], P[(i + 1) % n]
    t = rng.random()
    dx, dy = b[0] - a[0], b[1] - a[1]
    L = math.hypot(dx, dy)
    if L == 0:
        return None
    nx, ny = dy / L, -dx / L  # outward for CCW
    s = R + clearance
    return (a[0] + t * dx + nx * s, a[1] + t * dy + ny * s)


def clearance(rng, R):
    c = rng.random()
    if c < 0.15:
        return R * 1e-7
    if c < 0.6:
        return R * rng.random() * 0.3
    return R * rng.random() * 2.0


def touching_points(P, R):
    out = []
    n = len(P)
    for i in range(n):
        a, b = P[i], P[(i + 1) % n]
        cand = []
        if a[1] == b[1] and a[0] != b[0]:  # horizontal edge: midpoint pushed by R
            mx = (a[0] + b[0]) / 2
            cand += [(mx, a[1] + R), (mx, a[1] - R)]
        if a[0] == b[0] and a[1] != b[1]:
            my = (a[1] + b[1]) / 2
            cand += [(a[0] + R, my), (a[0] - R, my)]
        # vertex along an axis
        cand += [(a[0] + R, a[1]), (a[0] - R, a[1]), (a[0], a[1] + R), (a[0], a[1] - R)]
        for p in cand:
            if touching_exact(p, P, R):
                out.append(p)
    return out


def fmt(f):
    return " ".join(repr(float(c)) for p in f for c in p)


def run(bin_, cmd, poly_path, R, lines, budget):
    """Run query or check over lines. query stops at an undecided line (exit 1): record it as
    'stopped' and resume with the remaining lines. Returns a list of dicts (or None)."""
    res = [None] * len(lines)
    start = 0
    while start < len(lines):
        inp = "\n".join(lines[start:]) + "\n"
        args = [bin_, cmd, poly_path, "--radius", repr(R), "--json", "--budget", str(budget)]
        p = subprocess.run(args, input=inp, capture_output=True, text=True)
        outs = [json.loads(l) for l in p.stdout.splitlines() if l.strip()]
        for k, o in enumerate(outs):
            res[start + k] = o
        if len(outs) == len(lines) - start:
            break
        # stopped at line start+len(outs)
        idx = start + len(outs)
        res[idx] = {"verdict": "STOPPED", "rc": p.returncode, "stderr": p.stderr.strip()[-300:]}
        start = idx + 1
    return res


def synthetic(R):
    """Polygons with narrow slots / necks / channels near 2R (named)."""
    out = []
    for name, w in [("slot_eq", 2 * R), ("slot_lt", 2 * R * (1 - 1e-6)), ("slot_gt", 2 * R * (1 + 1e-6)),
                    ("slot_gt3", 2 * R * (1 + 1e-3)), ("slot_gt5", 2 * R * 1.05), ("slot_lt5", 2 * R * 0.95)]:
        # flask: a 12 x 10 box with cavity, slot of width w in the top wall (R-scaled)
        s = R * 4
        W, H, t = 12 * s, 10 * s, 1 * s
        cx = W / 2
        out.append((f"flask_{name}", [(0, 0), (W, 0), (W, H), (cx + w / 2, H), (cx + w / 2, H - t), (W - t, H - t),
                                      (W - t, t), (t, t), (t, H - t), (cx - w / 2, H - t), (cx - w / 2, H), (0, H)]))
        # U channel of width w and depth 6R
        d = 6 * R
        out.append((f"channel_{name}", [(0, 0), (w + 4 * R, 0), (w + 4 * R, d + 2 * R), (2 * R + w, d + 2 * R),
                                        (2 * R + w, 2 * R), (2 * R, 2 * R), (2 * R, d + 2 * R), (0, d + 2 * R)]))
        # neck: two vertices at distance w (V-notches meeting) with a wide bottle behind
        out.append((f"neck_{name}", [(0, 0), (10 * R, 0), (10 * R, 8 * R), (5 * R + w / 2, 8 * R), (8 * R, 10 * R),
                                     (8 * R, 14 * R), (2 * R, 14 * R), (2 * R, 10 * R), (5 * R - w / 2, 8 * R),
                                     (0, 8 * R)][::-1]))
    return out


def placements(P, R, rng, per):
    pts = []
    guard = 0
    while len(pts) < 12 * per and guard < 400 * per:
        guard += 1
        p = off_boundary(P, R, rng, clearance(rng, R))
        if p and admissible(p, P, R):
            pts.append(p)
    lines = []
    if len(pts) >= 3:
        for _ in range(per * 6):
            a, b = rng.sample(pts, 2)
            lines.append(fmt([a, b]))
        for _ in range(per):
            lines.append(fmt(rng.sample(pts, 3)))
    tp = touching_points(P, R)
    rng.shuffle(tp)
    touch = []
    for k in range(min(len(tp) // 2, per)):
        touch.append(fmt([tp[2 * k], tp[2 * k + 1]]))
    for k in range(min(len(tp), per // 2)):
        if pts:
            touch.append(fmt([tp[k], rng.choice(pts)]))
    for k in range(min(len(tp) // 3, per // 2)):
        touch.append(fmt([tp[3 * k], tp[3 * k + 1], tp[3 * k + 2]]))
    TOUCHING.update(touch)
    return lines + touch


def stepped(lines, res, per, rng):
    out = []
    cands = []
    for l, o in zip(lines, res):
        if not o or o.get("verdict") != "caging" or "kind" not in o:
            continue
        key = "critical_min_distance_bounds" if o["kind"] == "stretching" else "critical_max_distance_bounds"
        b = o.get(key)
        if not b or b[1] is None or not b[0] > 0:
            continue
        cands.append((l, 0.5 * (b[0] + b[1])))
    rng.shuffle(cands)
    for l, crit in cands[:per]:
        v = list(map(float, l.split()))
        if len(v) != 4:
            continue
        ax, ay, bx, by = v
        L = math.hypot(bx - ax, by - ay)
        mx, my, ux, uy = (ax + bx) / 2, (ay + by) / 2, (bx - ax) / L, (by - ay) / L
        for f in (0.9, 0.99, 0.999, 1.001, 1.01, 1.1):
            h = crit * f / 2
            out.append(fmt([(mx - ux * h, my - uy * h), (mx + ux * h, my + uy * h)]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="build/bin/cagekit")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--glyphs", type=int, default=12)
    ap.add_argument("--countries", type=int, default=3)
    ap.add_argument("--budget", type=float, default=1.5)
    ap.add_argument("--per", type=int, default=6)
    ap.add_argument("--rels", default="0.002,0.02,0.08,0.5")
    ap.add_argument("--synthetic", type=int, default=1)
    ap.add_argument("--synthetic-radii", default="0.5,0.1")
    ap.add_argument("--log", default="")
    args = ap.parse_args()
    rng = random.Random(args.seed)
    print(f"[disk-xval] seed {args.seed}", flush=True)
    polys = []
    gl = sorted(f for f in os.listdir(f"{SHAPES}/glyphs") if f.endswith(".json"))
    gl = [f for f in gl if 8 <= int(f.rsplit("_n", 1)[1][:-5]) <= 60]
    for f in rng.sample(gl, min(args.glyphs, len(gl))):
        polys.append((f, ccw(load(f"{SHAPES}/glyphs/{f}"))))
    co = sorted(f for f in os.listdir(f"{SHAPES}/countries") if f.endswith("_n50.json"))
    for f in rng.sample(co, min(args.countries, len(co))):
        polys.append((f, ccw(load(f"{SHAPES}/countries/{f}"))))
    here = os.path.dirname(os.path.abspath(__file__))
    for f in ("hourglass.json", "cup.json", "flask.json"):
        polys.append((f, ccw(load(os.path.join(here, "..", "examples", f)))))
    tally = dict(lines=0, valid=0, q_sandwich=0, q_theorem=0, q_certify=0, q_stopped=0, check_decided=0,
                 compared=0, compared_sandwich=0, caging=0, disagree=0, three=0, touching=0, stepped=0)
    disagreements = []
    log = open(args.log, "w") if args.log else None

    def one(name, P, R, extra_lines=None):
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
            json.dump({"vertices": [list(v) for v in P]}, fh)
            path = fh.name
        try:
            lines = extra_lines if extra_lines is not None else placements(P, R, rng, args.per)
            if not lines:
                return
            q = run(args.bin, "query", path, R, lines, args.budget)
            st = stepped(lines, q, max(1, args.per // 2), rng)
            if st:
                q += run(args.bin, "query", path, R, st, args.budget)
                lines = lines + st
            c = run(args.bin, "check", path, R, lines, args.budget)
            nst = len(st)
            for i, (l, a, b) in enumerate(zip(lines, q, c)):
                tally["lines"] += 1
                if a is None or b is None:
                    continue
                if a["verdict"] == "invalid":
                    continue
                tally["valid"] += 1
                m = a.get("method", "")
                if a["verdict"] == "STOPPED":
                    tally["q_stopped"] += 1
                    kind = None
                elif m.startswith("sandwich"):  # "sandwich" or "sandwich+snap"
                    tally["q_sandwich"] += 1
                    kind = "sandwich"
                elif m.startswith("theorem"):
                    tally["q_theorem"] += 1
                    kind = "theorem"
                else:
                    tally["q_certify"] += 1
                    kind = "certify"
                if b["verdict"] in ("caging", "not-caging"):
                    tally["check_decided"] += 1
                if kind and b["verdict"] in ("caging", "not-caging"):
                    tally["compared"] += 1
                    tally["compared_sandwich"] += kind == "sandwich"
                    tally["caging"] += b["verdict"] == "caging"
                    tally["three"] += len(l.split()) == 6
                    tally["stepped"] += i >= len(lines) - nst
                    tally["touching"] += l in TOUCHING
                    if a["verdict"] != b["verdict"]:
                        tally["disagree"] += 1
                        disagreements.append((name, R, l, a, b))
                        print(f"DISAGREE {name} R={R!r}: {l}\n  query: {json.dumps(a)}\n  check: {json.dumps(b)}",
                              flush=True)
                if log:
                    log.write(json.dumps({"poly": name, "R": R, "line": l, "query": a, "check": b}) + "\n")
        finally:
            os.unlink(path)

    for name, P in polys:
        xs = [v[0] for v in P]
        ys = [v[1] for v in P]
        diag = math.hypot(max(xs) - min(xs), max(ys) - min(ys))
        for rel in map(float, args.rels.split(",")):
            R = float(f"{rel * diag:.3g}")  # a short decimal radius
            one(name, P, R)
        print(f"[disk-xval] {name}: {json.dumps(tally)}", flush=True)
    if args.synthetic:
        for R in map(float, args.synthetic_radii.split(",")):
            for name, P in synthetic(R):
                one(name, ccw(P), R)
            print(f"[disk-xval] synthetic R={R}: {json.dumps(tally)}", flush=True)
    print(f"[disk-xval] total: {json.dumps(tally)}")
    if disagreements:
        print(f"[disk-xval] {len(disagreements)} DISAGREEMENTS")
        sys.exit(1)


if __name__ == "__main__":
    main()
