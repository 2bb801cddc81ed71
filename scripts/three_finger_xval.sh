#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Cross-validation of `cagekit query` with three fingers (and disk fingers) against
# `cagekit check`, through the command line of any cagekit binary (docs/testing.md):
#   scripts/three_finger_xval.sh BINARY [SEED] [SCALE]
# 38 point-finger scenes (polygon + base pair) at SCALE 1 plus disk-finger scenes; the third
# finger on a 50x50 grid around P and on every vertex / edge midpoint; bisection of query's
# verdict changes along grid rows to 1e-3 of the diagonal; invariance under exact
# similarities and finger permutations. Prints every problem with a one-line repro and the
# counts; exit code 1 when query disagreed with check or a verdict changed under an exact
# transform. The harness is ThreeFingerXval.Sweep in test_crossval of THIS tree's build
# (XVAL_TEST overrides the path). Knobs (environment): CAGEKIT_XVAL3_GRID (50),
# CAGEKIT_XVAL3_CHECK_BUDGET (0.5 s), CAGEKIT_XVAL3_CHECK_BISECT_BUDGET (2 s),
# CAGEKIT_XVAL3_QUERY_BUDGET (5 s, passed only if query has --budget), CAGEKIT_XVAL3_INVARIANCE
# (120 samples per scene), CAGEKIT_XVAL3_DISK (6 disk scenes), CAGEKIT_XVAL3_ONLY (one scene
# index), CAGEKIT_XVAL3_OUT (polygon files of the repros; default /tmp/cagekit-xval3-SEED).
set -euo pipefail
if [[ $# -lt 1 ]]; then
  sed -n '3,17p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
binary=$(readlink -f "$1")
seed=${2:-3}
scale=${3:-1}
here=$(cd "$(dirname "$0")/.." && pwd)
test_bin=${XVAL_TEST:-$here/build/tests/test_crossval}
if [[ ! -x $binary ]]; then echo "error: no cagekit binary at $1" >&2; exit 2; fi
if [[ ! -x $test_bin ]]; then
  echo "error: $test_bin missing: cmake --build build -j2 --target test_crossval" >&2
  exit 2
fi
export CAGEKIT_XVAL3_CLI=$binary CAGEKIT_SEED=$seed CAGEKIT_XVAL_SCALE=$scale
export CAGEKIT_XVAL3_OUT=${CAGEKIT_XVAL3_OUT:-/tmp/cagekit-xval3-$seed}
echo "[xval3] binary $binary ($(stat -c %y "$binary" | cut -d. -f1)), seed $seed, scale $scale"
set +e
nice -n 10 "$test_bin" --gtest_filter='ThreeFingerXval.Sweep' --gtest_color=no |
  grep --line-buffered -E '^\[xval3|Failure|FAILED|PASSED|SKIPPED'
rc=${PIPESTATUS[0]}
set -e
exit $(( rc == 0 ? 0 : 1 ))
