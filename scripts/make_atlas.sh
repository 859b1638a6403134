#!/usr/bin/env bash
# Makes the contest atlases of docs/atlas/ (README, "The contest atlas"), one command
# each, on this machine's cores. Usage: scripts/make_atlas.sh [BUILD_DIR] [NAME...]
# (names: min-pitch-radius first-collision-pitch speed-ratio speed-radius; all by
# default). Each folder is made afresh; the README gives the times on 2 cores.
set -euo pipefail
build=${1:-build}
shift || true
dv="$build/dragon-verify"
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(min-pitch-radius first-collision-pitch speed-ratio speed-radius)
j=$(nproc)
for n in "${names[@]}"; do
  rm -rf "docs/atlas/$n"
  case $n in
    min-pitch-radius)      args=(--atlas min_pitch --vary radius=3.0:6.0:0.05) ;;
    first-collision-pitch) args=(--atlas first_collision --vary pitch=0.45:0.65:0.005) ;;
    speed-ratio)           args=(--atlas max_head_speed --vary ratio=1.0:4.0:0.1) ;;
    speed-radius)          args=(--atlas max_head_speed --vary radius=4.0:6.0:0.1) ;;
    *) echo "make_atlas.sh: unknown atlas '$n'" >&2; exit 2 ;;
  esac
  echo "== $n: dragon-verify ${args[*]} -j $j -o docs/atlas/$n"
  /usr/bin/time -f "$n: %e s wall, %U s user" "$dv" "${args[@]}" -j "$j" -o "docs/atlas/$n" --no-progress | tail -1 || true
done
