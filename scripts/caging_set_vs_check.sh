#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# caging-set (exact regions of the whole plane, G_δ labels) against deciding a 50 x 50 grid of
# third-finger placements with `cagekit check` (certifying search) and `cagekit query` (G_δ),
# on a random convex or star n-gon (issue 4). Prints CPU seconds of each and the ratios.
# Usage: scripts/caging_set_vs_check.sh [BUILD] [convex|star] [N] [CHECK_BUDGET_S] [WHOLE]
# WHOLE=1: also time `caging-set --whole-curves` (the earlier arrangement) for the ratio.
set -euo pipefail
BUILD=${1:-build}
KIND=${2:-convex}
N=${3:-16}
BUDGET=${4:-0.5}
WHOLE=${5:-0}
CLI="$BUILD/bin/cagekit"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$KIND" "$N" "$tmp" <<'PY'
import json, math, random, sys
kind, n, tmp = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rng = random.Random(1000 * (kind == "star") + n)
r64 = lambda v: round(v * 64) / 64
V = []
for i in range(n):
    if kind == "convex":
        t, r = 2 * math.pi * (i + 0.5 + rng.uniform(-0.3, 0.3)) / n, 10
    else:
        t = 2 * math.pi * (i + 0.5 + rng.uniform(-0.2, 0.2)) / n
        r = (6 if i % 2 else 10) * (1 + rng.uniform(-0.05, 0.05))
    V.append([r64(r * math.cos(t)), r64(r * math.sin(t))])
json.dump({"name": f"{kind}{n}", "vertices": V}, open(f"{tmp}/P.json", "w"))
# Base fingers 0.05 outside the midpoints of edges 0 and n/3 (counterclockwise P: the outward
# normal of edge (p, q) is (dy, -dx)), so that C(a, b) is not empty; a 50 x 50 grid of third
# fingers on [-12, 12]^2.
def push(e):
    p, q = V[e], V[(e + 1) % n]
    dx, dy = q[0] - p[0], q[1] - p[1]; l = math.hypot(dx, dy)
    return [r64((p[0] + q[0]) / 2 + 0.05 * dy / l), r64((p[1] + q[1]) / 2 - 0.05 * dx / l)]
a, b = push(0), push(n // 3)
open(f"{tmp}/base", "w").write(f"{a[0]} {a[1]} {b[0]} {b[1]}\n")
with open(f"{tmp}/grid", "w") as g:
    for i in range(50):
        for j in range(50):
            x, y = -12 + 24 * (i + 0.5) / 50, -12 + 24 * (j + 0.5) / 50
            g.write(f"{a[0]} {a[1]} {b[0]} {b[1]} {x:.6f} {y:.6f}\n")
PY
cpu() { /usr/bin/time -f "%U %S %M" -o "$tmp/t" "$@" > "$tmp/out" 2>/dev/null || true
        tail -n 1 "$tmp/t" | awk '{printf "%.2f %d\n", $1 + $2, $3 / 1024}'; }
read ax ay bx by < "$tmp/base"
echo "base fingers: ($ax, $ay) ($bx, $by)"
read cs_t cs_m < <(cpu "$CLI" caging-set "$tmp/P.json" --base $ax $ay $bx $by --json --no-polyline)
cs_counts=$(python3 -c "import json,sys; j=json.load(open('$tmp/out')); c=j['counts']; print(c['faces_outside'], c['caging_faces'], round(j['caging_area'],3))")
if [ "$WHOLE" = 1 ]; then
  read wh_t wh_m < <(cpu "$CLI" caging-set "$tmp/P.json" --base $ax $ay $bx $by --json --no-polyline --whole-curves)
  wh_counts=$(python3 -c "import json,sys; j=json.load(open('$tmp/out')); c=j['counts']; print(c['faces_outside'], c['caging_faces'], round(j['caging_area'],3))")
fi
read ck_t ck_m < <(cpu "$CLI" check "$tmp/P.json" --budget "$BUDGET" < "$tmp/grid")
ck_counts=$(sort "$tmp/out" | uniq -c | tr '\n' ' ')
read q_t q_m < <(cpu "$CLI" query "$tmp/P.json" < "$tmp/grid")
q_counts=$(sort "$tmp/out" | uniq -c | tr '\n' ' ')
echo "$KIND n=$N"
echo "caging-set: ${cs_t} s CPU, ${cs_m} MB (faces outside P, caging faces, caging area: $cs_counts)"
[ "$WHOLE" = 1 ] && echo "caging-set --whole-curves: ${wh_t} s CPU, ${wh_m} MB (faces outside P, caging faces, caging area: $wh_counts)"
echo "check --budget $BUDGET on the 50x50 grid: ${ck_t} s CPU, ${ck_m} MB ($ck_counts)"
echo "query on the 50x50 grid: ${q_t} s CPU ($q_counts)"
python3 -c "print(f'ratios: check / caging-set = {$ck_t/max($cs_t,1e-9):.2f}, query / caging-set = {$q_t/max($cs_t,1e-9):.3f}')"
