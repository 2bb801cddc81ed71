# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers of the session-6 hunt scripts (scripts/hunt2_*.py): exact point/segment distances in
rationals, polygon files, and a batch runner for `cagekit query|check` that survives a run that
stops on an undecided line (exit 1): the line after the last printed verdict is recorded as a
missing verdict and the batch resumes after it."""
import json, os, subprocess, tempfile, time
from fractions import Fraction as F

TMP = tempfile.mkdtemp(prefix="cagekit-hunt2-")

def write_json(v, tag="p"):
    path = os.path.join(TMP, f"{tag}-{len(os.listdir(TMP))}.json")
    with open(path, "w") as f:
        json.dump({"vertices": [[float(x), float(y)] for x, y in v]}, f)
    return path

def load(path):
    with open(path) as f:
        return [(F(x), F(y)) for x, y in json.load(f)["vertices"]]

def seg_d2(p, a, b):
    ax, ay = a; bx, by = b; px, py = p
    dx, dy = bx - ax, by - ay
    L = dx * dx + dy * dy
    t = ((px - ax) * dx + (py - ay) * dy) / L
    t = min(F(1), max(F(0), t))
    qx, qy = ax + t * dx - px, ay + t * dy - py
    return qx * qx + qy * qy

def inside(p, v):
    # even-odd, exact; boundary counts as not inside (returned separately by d2 == 0)
    x, y = p; c = False
    n = len(v)
    for i in range(n):
        (x1, y1), (x2, y2) = v[i], v[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            xi = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if xi > x: c = not c
    return c

def dist2(p, v):
    return min(seg_d2(p, v[i], v[(i + 1) % len(v)]) for i in range(len(v)))

def admissible(p, v, r):
    """exact: a disk of radius r at p does not penetrate P"""
    if inside(p, v) and dist2(p, v) > 0: return False
    return dist2(p, v) >= F(r) * F(r) if r else not (inside(p, v) and dist2(p, v) > 0)

def fmt(x):
    return repr(float(x))

def line_of(fs):
    return " ".join(fmt(c) for p in fs for c in p)

BIN = os.environ.get("CAGEKIT", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "bin", "cagekit"))

def run(cmd, poly, args, lines, timeout=3600):
    """-> list of (line, verdict or None, error text), total seconds"""
    res = []
    rest = list(lines)
    t0 = time.time()
    while rest:
        p = subprocess.run(["nice", BIN, cmd, poly] + args, input="\n".join(rest) + "\n",
                           capture_output=True, text=True, timeout=timeout)
        out = [l for l in p.stdout.splitlines()]
        for l, o in zip(rest, out):
            res.append((l, o, ""))
        if len(out) >= len(rest):
            if p.returncode not in (0, 2):
                res[-1] = (res[-1][0], res[-1][1], f"rc={p.returncode} {p.stderr.strip()}")
            break
        # the run stopped at line len(out)
        res.append((rest[len(out)], None, f"rc={p.returncode} {p.stderr.strip()}"))
        rest = rest[len(out) + 1:]
    return res, time.time() - t0

PYTH = [(1, 0), (F(3, 5), F(4, 5)), (F(4, 5), F(3, 5)), (F(5, 13), F(12, 13)), (F(12, 13), F(5, 13)),
        (F(8, 17), F(15, 17)), (F(15, 17), F(8, 17)), (0, 1)]
UNITS = sorted({(sx * F(a), sy * F(b)) for a, b in PYTH for sx in (1, -1) for sy in (1, -1)})
