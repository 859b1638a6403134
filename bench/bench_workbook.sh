#!/usr/bin/env bash
# bench_workbook.sh [BUILD]: checking dragon solve's result1.xlsx and result4.xlsx cell
# by cell (goal: result1 in <= 5 s on 2 cores); the median of three runs of each.
set -euo pipefail
B=${1:-build}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$B/dragon" solve -o "$T" >/dev/null
for wb in result1 result4; do
  times=()
  for i in 1 2 3; do
    s=$(date +%s.%N)
    "$B/dragon-verify" --workbook "$T/$wb.xlsx" >/dev/null
    times+=("$(awk -v a="$(date +%s.%N)" -v b="$s" 'BEGIN { printf "%.2f", a - b }')")
  done
  printf '%s: %s s (median of 3; runs %s)\n' "$wb" "$(printf '%s\n' "${times[@]}" | sort -n | sed -n 2p)" "${times[*]}"
done
