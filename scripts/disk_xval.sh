#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Cross-check of `cagekit query --radius R` (disk-finger sandwich + snapping) against
# `cagekit check --radius R` (the certifying search; its definite verdicts are proofs) on shared
# glyphs and countries, the examples and synthetic slots / channels / necks of width near 2R.
# Any disagreement where check is decisive is printed (DISAGREE ...) and the exit code is 1.
# Usage: scripts/disk_xval.sh [BUILD_DIR] [SEED] [extra options of scripts/disk_xval.py]
#   e.g. scripts/disk_xval.sh build 3 --glyphs 6 --countries 2 --per 4 --rels 0.01,0.1,1.0
set -euo pipefail
build=${1:-build}
seed=${2:-1}
shift 2 || true
here=$(cd "$(dirname "$0")" && pwd)
# a private copy of the binary: rebuilding during a long run must not break it
bin=$(mktemp /tmp/cagekit_xval.XXXXXX)
cp "$build/bin/cagekit" "$bin"
chmod 755 "$bin"
trap 'rm -f "$bin"' EXIT
python3 "$here/disk_xval.py" --bin "$bin" --seed "$seed" "$@"
