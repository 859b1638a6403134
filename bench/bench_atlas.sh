#!/usr/bin/env bash
# bench_atlas.sh [BUILD]: the atlas's speed goals (issue #26) on this machine's cores:
# the 61-point p*(R) atlas (R = 3.0..6.0 m in 0.05 m steps) at the tolerance 1e-12
# (goal <= 10 min on 2 cores) and at 1e-9 (goal <= 3 min). Prints one line per run:
# the tolerance, wall and CPU seconds, and the atlas's summary line. Run from the
# source folder; the atlases go to a temporary folder. ~15 min on 2 cores.
set -euo pipefail
B=${1:-build}
[ -x "$B/dragon-verify" ] || { echo "bench_atlas.sh: $B/dragon-verify: not an executable" >&2; exit 2; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
for tol in 1e-12 1e-9; do
  /usr/bin/time -f "%e %U %S" -o "$T/t" "$B/dragon-verify" --atlas min_pitch --vary radius=3.0:6.0:0.05 --tolerance "$tol" \
    -j "$(nproc)" --no-progress -o "$T/a$tol" > "$T/log" || true
  awk -v tol="$tol" -v s="$(tail -1 "$T/log")" '{ printf "p*(R), 61 points, tolerance %s: %.1f s wall, %.1f s CPU -- %s\n", tol, $1, $2 + $3, s }' "$T/t"
done
