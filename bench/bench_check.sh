#!/usr/bin/env bash
# bench_check.sh BUILD [CASE ...]: what re-checking a certificate costs against its proof
# (issue #27: at most 2 times; a safe_until [0, T*] certificate at most 20 MB). For each
# case: dragon-verify deciding it alone with --certificates (wall and CPU seconds), then
# dragon-check on the certificate it wrote (wall, CPU, peak memory), the ratio of the
# two CPU times and the certificate's size. Run from the source folder. Prints a
# Markdown table. One run on a shared 2-core machine varies by +-30 %.
set -euo pipefail
if [ $# -lt 1 ]; then echo "usage: bench/bench_check.sh BUILD [CASE ...]" >&2; exit 2; fi
B=$(cd "$1" && pwd)
shift
for exe in dragon-verify dragon-check; do
  [ -x "$B/$exe" ] || { echo "bench_check.sh: $B/$exe: not an executable (build it first)" >&2; exit 2; }
done
[ -f cases/dragon-first-collision.json ] || { echo "bench_check.sh: run from the source folder" >&2; exit 2; }
if [ $# -eq 0 ]; then
  set -- cases/dragon-state-t300.json cases/path-straight-line.json cases/dragon-safe-until-tstar.json \
    cases/dragon-first-collision.json cases/dragon-uturn-safe.json cases/dragon-min-pitch.json \
    cases/path-s-bend-max-head-speed.json cases/max-head-speed-ratio-2.3-window-end.json cases/dragon-max-head-speed.json
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
echo "| certificate | proof wall / CPU | check wall / CPU | check / proof (CPU) | memory | size |"
echo "|---|---|---|---|---|---|"
for f in "$@"; do
  id=$(basename "$f" .json)
  rm -rf "$T/c" && mkdir "$T/c"
  /usr/bin/time -f "%e %U %S" -o "$T/v" "$B/dragon-verify" --no-progress --certificates "$T/c" "$f" >/dev/null 2>&1 || true
  cert="$T/c/$id.json"
  if [ ! -f "$cert" ]; then echo "| \`$id\` | no certificate written | | | | |"; continue; fi
  /usr/bin/time -f "%e %U %S %M" -o "$T/k" "$B/dragon-check" "$cert" > "$T/out" 2>&1 || true
  verdict=$(cut -d' ' -f1 "$T/out")
  read -r vw vu vs < "$T/v"
  read -r kw ku ks km < "$T/k"
  awk -v id="$id" -v vw="$vw" -v vu="$vu" -v vs="$vs" -v kw="$kw" -v ku="$ku" -v ks="$ks" -v km="$km" \
      -v sz="$(stat -c %s "$cert")" -v v="$verdict" \
      'BEGIN { vc = vu + vs; kc = ku + ks
               printf "| `%s` (%s) | %.2f / %.2f s | %.2f / %.2f s | %.1f | %.0f MB | %.0f kB |\n", id, v, vw, vc, kw, kc, (vc > 0 ? kc / vc : 0), km / 1024, sz / 1024 }'
done
