#!/bin/bash
# tighten_test.sh DRAGON_VERIFY CASE: --tighten must certify (exit 0) and report a
# bracket no wider than 1e-12: in the sentence ("certified digits: ... in [lo, hi]")
# and as the JSON verdict's "bracket": ["lo", "hi"] (the same exact texts); the
# verdict's "seconds" is the claim's wall time (the candidate search included).
set -u
t0=$(date +%s.%N)
out=$("$1" --no-progress --json --tighten "$2") || { echo "$out"; echo "FAIL: not certified"; exit 1; }
t1=$(date +%s.%N)
echo "$out"
br=$(printf '%s\n' "$out" | sed -n 's/.*certified digits: [^[]*\[\([0-9.]*\), \([0-9.]*\)\].*/\1 \2/p' | head -1)
[ -n "$br" ] || { echo "FAIL: no bracket in the sentence"; exit 1; }
js=$(printf '%s\n' "$out" | sed -n 's/.*"bracket":\["\([0-9.]*\)","\([0-9.]*\)"\].*/\1 \2/p' | head -1)
[ "$js" = "$br" ] || { echo "FAIL: the JSON bracket '$js' is not the sentence's '$br'"; exit 1; }
sec=$(printf '%s\n' "$out" | grep -o '"matches":[a-z]*,"reason":".*","seconds":[0-9.]*' | head -1 | sed 's/.*"seconds"://')
awk -v s="$sec" -v a="$t0" -v b="$t1" 'BEGIN {
  w = b - a; printf "seconds %s, wall time of the command %.3f s\n", s, w;
  if (!(s <= w + 0.05 && s >= w - 1.0)) { print "FAIL: seconds is not the claim'"'"'s wall time"; exit 1 } }' || exit 1
# exact: both ends have the same number of decimals; as integers in units of the
# last place (below 2^53, so awk's doubles hold them exactly) the width is hi - lo
echo "$br" | awk '{
  split($1, a, "."); split($2, b, ".");
  if (length(a[2]) != length(b[2]) || length(a[1] a[2]) > 16 || (a[1] a[2]) + 0 >= 9007199254740992 || (b[1] b[2]) + 0 >= 9007199254740992) { print "FAIL: ends not comparable: " $0; exit 1 }
  lo = (a[1] a[2]) + 0; hi = (b[1] b[2]) + 0; d = length(a[2]);
  # 1e-12 in units of 10^-d
  lim = 1; for (i = 12; i < d; ++i) lim *= 10; if (d < 12) lim = 0;
  printf "bracket [%s, %s]: width %d units of 1e-%d (at most %d)\n", $1, $2, hi - lo, d, lim;
  if (!(hi > lo && hi - lo <= lim)) { print "FAIL: bracket wider than 1e-12"; exit 1 }
}'
