#!/usr/bin/env bash
# `make demo`: the main jobs on the bundled examples; pictures go to out/.
set -euo pipefail
CAGEKIT=${1:-build/bin/cagekit}
mkdir -p out
run() { echo "\$ $*"; "$@"; echo; }

echo "== An hourglass-shaped part and two point fingers: every two-finger cage, exactly"
run "$CAGEKIT" two-finger examples/hourglass.json --svg out/hourglass-two-finger.svg --slice 1.5 4.5

echo "== Is each placement a cage? Exact answers (query) and certified ones (check)"
printf '1.5 4.5 4.5 4.5\n-1 4.5 7 4.5\n1.5 4.5 4.5 4.5 3 20\n' > out/hourglass-placements.txt
cat out/hourglass-placements.txt; echo
run "$CAGEKIT" query examples/hourglass.json --json < out/hourglass-placements.txt
run "$CAGEKIT" check examples/hourglass.json --svg out/hourglass-check.svg < out/hourglass-placements.txt

echo "== Three fingers: where may the third finger go? The exact caging set C(a, b) of a triangle"
run "$CAGEKIT" caging-set examples/triangle.json --base 2 -0.05 -0.05 1.5 --svg out/triangle-caging-set.svg
printf '2 -0.05 -0.05 1.5 2.1 1.6\n2 -0.05 -0.05 1.5 2.5 2\n' | "$CAGEKIT" query examples/triangle.json
echo

echo "== A hollow flask: a disk finger of radius 0.6 inside cannot leave through the slot"
run "$CAGEKIT" free-space examples/flask.json --radius 0.6 --at 6 5 6 11
run "$CAGEKIT" render examples/flask.json 6 5 --radius 0.6 -o out/flask.svg
echo "== Disk fingers of radius 0.2 squeezing the hourglass waist (query answers disk lines soundly)"
printf -- '-0.15 4.5 6.15 4.5\n-0.25 4.5 6.25 4.5\n' | "$CAGEKIT" query examples/hourglass.json --radius 0.2
echo
echo "Pictures written to out/: $(ls out/*.svg | tr '\n' ' ')"
