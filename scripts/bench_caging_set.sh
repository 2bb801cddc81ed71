#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# caging-set scaling (issue 4): one benchmark size per process (peak RSS per size), each with a
# CPU-time limit, then a table and the least-squares growth exponents of time, faces and
# curves in n. Usage: scripts/bench_caging_set.sh [BUILD] [LIMIT_SECONDS] [KINDS] [SIZES]
#   e.g. scripts/bench_caging_set.sh build 900 "Convex Star" "8 16 32 64"
# KINDS: Convex Star RegularConvex RegularStar (geometry, constant oracle), Labelled_<kind>
# (exact G_δ label for every face), Whole_<kind> (whole circles and limaçons: the earlier
# arrangement, for the ratio), NoClip_<kind> (valid pieces, not clipped: the arrangement before
# clipping), AtPart_<kind> / AtPartNoClip_<kind> (base fingers at the part, C(a, b) not empty,
# exact G_δ labels; clipped / not), GlyphC with SIZES "1" (clipped) or "0" (not clipped; does
# not finish in 420 s). Each run is niced (the machine is shared).
set -uo pipefail
BUILD=${1:-build}
LIMIT=${2:-900}
KINDS=${3:-"Convex Star"}
SIZES=${4:-"8 16 32 64"}
out="$BUILD/bench-results/caging_set"
mkdir -p "$out"
# SKIP_RUN=1: only tabulate the JSON files already in $out.
for k in $KINDS; do
  [ "${SKIP_RUN:-0}" = 1 ] && break
  for n in $SIZES; do
    f="$out/${k}_$n.json"
    echo "== BM_$k/$n (limit ${LIMIT}s CPU)" >&2
    ( ulimit -t "$LIMIT"; nice "$BUILD/bench/bench_caging_set" --benchmark_filter="^BM_$k/$n/" \
        --benchmark_format=json > "$f" 2> "$out/${k}_$n.err" ) || echo "   stopped (limit or error): see $out/${k}_$n.err" >&2
  done
done
python3 - "$out" $KINDS <<'PY'
import json, math, sys, glob, os
out, kinds = sys.argv[1], sys.argv[2:]
def fit(pts):
    pts = [(math.log(n), math.log(v)) for n, v in pts if v > 0]
    if len(pts) < 2: return float('nan')
    mx = sum(x for x, _ in pts) / len(pts); my = sum(y for _, y in pts) / len(pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
print("| polygon | n | curves | supports (pieces/whole) | edges | faces | arcs dropped | curves s | arrangement s | polylines s | samples s | labels s | total CPU s | peak RSS MB | caging faces |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for k in kinds:
    rows = []
    for f in glob.glob(os.path.join(out, f"{k}_*.json")):
        try: b = json.load(open(f))["benchmarks"][0]; b["n"]
        except Exception: continue
        rows.append(b)
    rows.sort(key=lambda b: b["n"])
    for b in rows:
        sp = f"{int(b['supports'])} ({int(b.get('supports_in_pieces', 0))}/{int(b.get('supports_whole', 0))})"
        print(f"| {k.lower()} | {int(b['n'])} | {int(b['curves'])} | {sp} | {int(b['edges'])} | {int(b['faces'])} | {int(b.get('arcs_dropped', 0))} | "
              f"{b['curves_s']:.2f} | {b['arr_s']:.2f} | {b['polylines_s']:.2f} | {b['samples_s']:.2f} | {b.get('labels_s', 0):.2f} | {b['total_s']:.2f} | {b['rss_MB']:.0f} | {int(b.get('caging_faces', 0))} |")
    if rows:
        print(f"\n{k}: exponents (least squares, log-log): total time n^{fit([(b['n'], b['total_s']) for b in rows]):.2f}, "
              f"faces n^{fit([(b['n'], b['faces']) for b in rows]):.2f}, curves n^{fit([(b['n'], b['curves']) for b in rows]):.2f}, "
              f"memory n^{fit([(b['n'], b['rss_MB']) for b in rows]):.2f}\n")
PY
