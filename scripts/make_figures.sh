#!/usr/bin/env bash
# The README's pictures, regenerated from the built binaries: bash scripts/make_figures.sh
set -euo pipefail
cd "$(dirname "$0")/.."
D=build/dragon
out=docs/img
mkdir -p "$out"
# Q2: the first collision (the upper end of the certified bracket, where head and body 8 overlap)
$D draw --time 412.4738376823 -o "$out/first-collision.png"
# Q3: the critical contact at the lower end of the solver's pitch bracket (head vs body 19)
t=$($D pitch --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["t_collision"])')
p=$($D pitch --json | python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["pitch_lo"]))')
$D draw --pitch "$p" --time "$t" -o "$out/min-pitch-contact.png"
# Q4-5: the U-turn at the speed peak, zoomed on the turning circle, and the peak against time
$D draw --path uturn --time 14.48 --zoom 0 0 13 -o "$out/uturn-peak.png"
$D plot speed --peak -o "$out/speed-peak.png"
$D plot margin -o "$out/margin.png"
# any path: the loop that crosses itself, just after the head runs into body 10
$D draw --case cases/path-loop-first-collision.json --time 17.6 --size 900 700 -o "$out/path-loop.png"
# a verifier certificate, drawn
if [ -x build/dragon-verify ]; then
  tmp=$(mktemp -d)
  build/dragon-verify --certificates "$tmp" cases/collide-head-body8-at-412.json >/dev/null
  $D draw --certificate "$tmp/collide-head-body8-at-412.json" -o "$out/certificate-412.png"
  rm -rf "$tmp"
fi
ls -l "$out"
