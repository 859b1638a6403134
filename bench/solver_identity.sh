#!/bin/bash
# The solver's answers on 15 runs (collide on the spiral, paths, a mixed troupe,
# the U-turn; pitch at two radii), printed for a bit-for-bit comparison of two
# builds: bash bench/solver_identity.sh OLD_BUILD > a; ... NEW_BUILD > b; cmp a b.
D=$(cd "${1:-build}" && pwd)
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT"
for a in "" "--pitch 0.45" "--pitch 0.6" "--speed 2" "--benches 80" "--pitch 0.32 --start-turn 30" "--pitch 0.5 --speed 0.5" \
  "--case cases/path-loop-first-collision.json" "--case cases/path-keyhole-legs-collide.json" \
  "--case cases/mixed-troupe-first-collision.json" "--case cases/path-hairpin-jump.json" "--case cases/dragon-uturn.json" "--case cases/path-loop-collides-by.json"; do
  echo "== collide $a"; "$D"/dragon collide --json $a 2>&1
done
echo "== pitch"; "$D"/dragon pitch --json 2>&1
echo "== pitch R3.05"; "$D"/dragon pitch --json --radius 3.05 2>&1 | head -c 2000
