#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Placements for unequal disk fingers (docs/performance.md, "Unequal disk fingers").

  unequal_radii_lines.py random GLYPH.json N SEED          # N random pairs in the grown bbox
  unequal_radii_lines.py grasps GLYPH.json R S [BIN]       # pulled-back immobilizing grasps
  unequal_radii_lines.py perline GLYPH.json LINES R S BUDGET [BIN]  # one query per line, tally
"""
import collections, json, os, random, subprocess, sys, time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_BIN = os.path.join(HERE, "..", "build", "bin", "cagekit")


def random_lines(path, n, seed):
    v = json.load(open(path))["vertices"]
    xs = [p[0] for p in v]; ys = [p[1] for p in v]
    pad = 0.1 * ((max(xs) - min(xs)) ** 2 + (max(ys) - min(ys)) ** 2) ** 0.5
    rng = random.Random(seed)
    for _ in range(n):
        print(" ".join("%.4f" % c for c in (rng.uniform(min(xs) - pad, max(xs) + pad), rng.uniform(min(ys) - pad, max(ys) + pad),
                                             rng.uniform(min(xs) - pad, max(xs) + pad), rng.uniform(min(ys) - pad, max(ys) + pad))))


def grasp_lines(path, r, s, binary):
    out = subprocess.run([binary, "two-finger", path, "--radius", r, "--radius2", s, "--json"],
                         capture_output=True, text=True, check=True).stdout
    for c in json.loads(out)["capture_ranges"]:
        (ax, ay), (bx, by) = c["centres"]
        sign = 1 if c["kind"] == "squeezing" else -1
        for t in (1e-3, 0.01, 0.03, 0.08):
            ex, ey = ax - bx, ay - by
            print("%.6f %.6f %.6f %.6f" % (ax + sign * t * ex, ay + sign * t * ey, bx - sign * t * ex, by - sign * t * ey))


def perline(path, lines, r, s, budget, binary):
    tally = collections.Counter()
    times = []
    for line in open(lines):
        t0 = time.time()
        p = subprocess.run([binary, "query", path, "--radius", r, "--radius2", s, "--json", "--budget", budget],
                           input=line, capture_output=True, text=True)
        times.append(time.time() - t0)
        if p.returncode == 1:
            tally["undecided"] += 1
            continue
        j = json.loads(p.stdout.strip().splitlines()[-1])
        if j["verdict"] == "invalid":
            tally["invalid"] += 1
            continue
        m = j.get("method", "")
        tally["certifier" if m.startswith("certifying") else "sandwich/theorem"] += 1
        tally[j["verdict"]] += 1
    times.sort()
    print(os.path.basename(path), dict(tally), "median s/line %.3f" % times[len(times) // 2])


if __name__ == "__main__":
    a = sys.argv
    if a[1] == "random":
        random_lines(a[2], int(a[3]), int(a[4]))
    elif a[1] == "grasps":
        grasp_lines(a[2], a[3], a[4], a[5] if len(a) > 5 else DEFAULT_BIN)
    elif a[1] == "perline":
        perline(a[2], a[3], a[4], a[5], a[6], a[7] if len(a) > 7 else DEFAULT_BIN)
    else:
        sys.exit(__doc__)
