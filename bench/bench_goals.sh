#!/usr/bin/env bash
# bench_goals.sh [--audit] BUILD [BUILD ...]: the speed goals of issue #28, measured
# for one or more builds side by side in one run (for a before/after table, build the
# old commit in a worktree and pass both folders). Run from the source folder: every
# build decides this tree's cases. Prints a Markdown table: one row per goal, one
# column per build, wall seconds (CPU seconds where the goal is about CPU).
# --audit adds `--audit 300` over every kind (about 20 min a build on 2 cores).
# Timings on a shared 2-core machine vary by +-30 % from run to run: compare columns
# of one run, not runs.
set -euo pipefail
AUDIT=0
if [ "${1:-}" = "--audit" ]; then AUDIT=1; shift; fi
if [ $# -lt 1 ]; then echo "usage: bench/bench_goals.sh [--audit] BUILD [BUILD ...]" >&2; exit 2; fi
for B in "$@"; do
  for exe in dragon dragon-verify; do
    [ -x "$B/$exe" ] || { echo "bench_goals.sh: $B/$exe: not an executable (build it first)" >&2; exit 2; }
  done
done
[ -f cases/dragon-first-collision.json ] || { echo "bench_goals.sh: run from the source folder" >&2; exit 2; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

# wall and CPU (user + sys) seconds of one command, its output discarded; bash's own
# `time` (getrusage, printed to the millisecond: /usr/bin/time's %U and %S are in
# hundredths, too coarse for the 20 ms of `dragon collide`)
run1() {
  local TIMEFORMAT='%R %U %S'
  { time "$@" >/dev/null 2>&1 || true; } 2> "$T/t"
  awk '{printf "%.3f %.3f\n", $1, $2 + $3}' "$T/t"
}
# the median over N runs (by wall time): "wall cpu"
median() { local n=$1; shift; for _ in $(seq "$n"); do run1 "$@"; done | sort -n | sed -n "$(( (n + 1) / 2 ))p"; }

declare -A R
for B in "$@"; do
  echo "bench_goals.sh: measuring $B ..." >&2
  R[$B,main]=$(median 1 "$B/dragon-verify" --no-progress cases/*.json)
  R[$B,fc]=$(median 3 "$B/dragon-verify" --no-progress cases/dragon-first-collision.json)
  R[$B,collide]=$(median 5 "$B/dragon" collide)
  R[$B,pitch12]=$(median 1 "$B/dragon-verify" --no-progress cases/dragon-min-pitch-1e-12.json)
  R[$B,speed]=$(median 3 "$B/dragon-verify" --no-progress cases/dragon-max-head-speed.json)
  R[$B,uturn]=$(median 3 "$B/dragon-verify" --no-progress cases/dragon-uturn-safe.json)
  R[$B,pitch]=$(median 3 "$B/dragon" pitch)
  mkdir -p "$T/wb"
  "$B/dragon" solve -o "$T/wb" >/dev/null
  R[$B,wb]=$(median 3 "$B/dragon-verify" --workbook "$T/wb/result1.xlsx")
  rm -rf "$T/wb"
  if [ $AUDIT = 1 ]; then
    R[$B,audit]=$(median 1 "$B/dragon-verify" --audit 300 --seed 1 --kinds state,collision_at,first_collision,min_pitch,uturn_state,max_head_speed --no-progress --out "$T/refuted")
  fi
done

wall() { echo "${R[$1,$2]}" | cut -d' ' -f1; }
cpu() { echo "${R[$1,$2]}" | cut -d' ' -f2; }
row() { # label key goal
  local line="| $1 |"
  for B in "${BUILDS[@]}"; do line="$line $(wall "$B" "$2") s |"; done
  echo "$line $3 |"
}
BUILDS=("$@")
head="| goal (wall seconds unless said) |"
sep="|---|"
for B in "${BUILDS[@]}"; do head="$head $B |"; sep="$sep---|"; done
echo "$head goal |"
echo "$sep---|"
row "\`dragon-verify cases/*.json\` ($(ls cases/*.json | wc -l) cases)" main "<= 20 s"
row "\`first_collision\` T* +- 1e-10 s (cases/dragon-first-collision.json, median of 3)" fc "<= 1 s"
line="| its CPU / \`dragon collide\`'s CPU |"
for B in "${BUILDS[@]}"; do
  line="$line $(awk -v a="$(cpu "$B" fc)" -v b="$(cpu "$B" collide)" 'BEGIN { printf "%.1f (%.2f s / %.3f s)", a / b, a, b }') |"
done
echo "$line <= 10 |"
row "\`min_pitch\` +- 1e-12 m (cases/dragon-min-pitch-1e-12.json)" pitch12 "<= 2 s"
row "\`max_head_speed\` -100..100 s (cases/dragon-max-head-speed.json, median of 3)" speed "<= 1.5 s"
row "U-turn \`safe_until\` -100..100 s (cases/dragon-uturn-safe.json, median of 3)" uturn "<= 1 s"
row "\`dragon collide\`, whole process (median of 5)" collide "<= 0.05 s"
row "\`dragon pitch\`, whole process (median of 3)" pitch "<= 1.5 s"
row "\`dragon-verify --workbook result1.xlsx\` (median of 3)" wb "<= 1 s"
if [ $AUDIT = 1 ]; then row "\`--audit 300\` over every kind (seed 1)" audit "<= 300 s"; fi
