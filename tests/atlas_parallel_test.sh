#!/bin/bash
# atlas_parallel_test.sh DRAGON_VERIFY: an atlas decided as separate jobs by GNU parallel
# -- with the local host written as an sshlogin (":"), as a run across hosts would name
# each host -- and merged, equals the atlas decided in one process (every column but
# the seconds); results of another atlas are refused.
set -euo pipefail
dv=$1
command -v parallel >/dev/null || { echo "FAIL: GNU parallel is not installed (scripts/install-deps.sh installs it)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args=(--atlas uturn --vary radius=4:5:0.25 --vary ratio=1.5:2.5:1 --tolerance 1e-11)
"$dv" "${args[@]}" -o "$tmp/single" -j 2 --no-progress > "$tmp/single.log"
grep -q "atlas: 10 points, 10 certified" "$tmp/single.log" || { cat "$tmp/single.log"; echo "FAIL: single-process atlas"; exit 1; }
"$dv" "${args[@]}" --emit -o "$tmp/dist" > "$tmp/emit.log"
n=$(ls "$tmp/dist/points" | wc -l)
[ "$n" = 10 ] || { echo "FAIL: $n point files, not 10"; exit 1; }
# two jobs at a time on the host ":" (this machine, no ssh), each deciding a few points
ls "$tmp/dist/points/"*.json | parallel --sshlogin 2/: -N 3 "$dv" --jsonl --no-progress {} > "$tmp/results.jsonl"
[ "$(wc -l < "$tmp/results.jsonl")" = 10 ] || { echo "FAIL: not 10 result lines"; exit 1; }
# in any order, split over files
shuf "$tmp/results.jsonl" > "$tmp/shuffled.jsonl"
head -4 "$tmp/shuffled.jsonl" > "$tmp/a.jsonl"
tail -n +5 "$tmp/shuffled.jsonl" > "$tmp/b.jsonl"
"$dv" --atlas-merge "$tmp/dist" "$tmp/b.jsonl" "$tmp/a.jsonl"
strip() { awk -F, -v OFS=, '{ NF -= 2; print }' "$1"; }  # seconds and boxes last
diff <(strip "$tmp/single/atlas.csv") <(strip "$tmp/dist/atlas.csv") || { echo "FAIL: the merged atlas.csv differs"; exit 1; }
diff <(sed 's/"seconds":[0-9.]*//' "$tmp/single/atlas.jsonl") <(sed 's/"seconds":[0-9.]*//' "$tmp/dist/atlas.jsonl") ||
  { echo "FAIL: the merged atlas.jsonl differs"; exit 1; }
for f in atlas.svg atlas.png; do [ -s "$tmp/dist/$f" ] || { echo "FAIL: no $f"; exit 1; }; done
# a result of the other atlas is refused with exit 2, naming the file, line and field
set +e
msg=$("$dv" --atlas-merge "$tmp/dist" "$tmp/single/atlas.jsonl" 2>&1 >/dev/null); rc=$?
set -e
[ "$rc" = 0 ] || { echo "$msg"; echo "FAIL: the single run's rows are this atlas's (same manifest), rc $rc"; exit 1; }
"$dv" --atlas uturn --vary radius=4:5:0.5 --tolerance 1e-11 --emit -o "$tmp/other" > /dev/null
head -1 "$tmp/results.jsonl" > "$tmp/one.jsonl"
set +e
msg=$("$dv" --atlas-merge "$tmp/other" "$tmp/one.jsonl" 2>&1); rc=$?
set -e
[ "$rc" = 2 ] || { echo "$msg"; echo "FAIL: another atlas's result merged (rc $rc)"; exit 1; }
grep -q "one.jsonl:1: manifest: a result of the atlas" <<< "$msg" || { echo "$msg"; echo "FAIL: message"; exit 1; }
# bad input on the command line: exit 2, the option and field named, nothing written
bad() {
  local want=$1; shift
  set +e
  local m; m=$("$dv" "$@" 2>&1); local rc=$?
  set -e
  [ "$rc" = 2 ] || { echo "$m"; echo "FAIL: $* exited $rc, not 2"; exit 1; }
  grep -qF -- "$want" <<< "$m" || { echo "$m"; echo "FAIL: '$want' not in the message of $*"; exit 1; }
}
bad "LO 2 is above HI 1" --atlas first_collision --vary pitch=2:1:0.1 -o "$tmp/x"
bad "STEP 0 must be > 0" --atlas first_collision --vary pitch=1:2:0 -o "$tmp/x"
bad "more than 10000 points" --atlas first_collision --vary pitch=0:1:0.00001 -o "$tmp/x"
bad "unknown field 'colour'" --atlas first_collision --vary colour=1:2:1 -o "$tmp/x"
bad "'radius' does not apply to first_collision" --atlas first_collision --vary radius=4:5:1 -o "$tmp/x"
bad "unknown kind 'speed'" --atlas speed --vary radius=4:5:1 -o "$tmp/x"
bad "--atlas needs -o DIR" --atlas uturn --vary radius=4:5:1
bad "go with --atlas KIND" --vary radius=4:5:1 -o "$tmp/x"
bad "-j needs a whole number" --atlas uturn --vary radius=4:5:1 -j 0 -o "$tmp/x"
bad "already holds this atlas" "${args[@]}" -o "$tmp/single"
bad "no manifest.json" --resume "$tmp/nowhere"
bad "not from --pitch" --atlas uturn --vary radius=4:5:1 --pitch 0.5 -o "$tmp/x"
[ ! -e "$tmp/x" ] || { echo "FAIL: bad input created $tmp/x"; exit 1; }
echo "atlas parallel test: all checks passed"
