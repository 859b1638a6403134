#!/usr/bin/env bash
# Every shipped case's certificate, re-checked by the independent checker:
#   bash scripts/check-certificates.sh [BUILD_DIR] [CASE... | --audit N [AUDIT OPTION...]]
# dragon-verify --certificates writes one certificate per CERTIFIED or REFUTED case
# (cases/*.json unless cases are given; with --audit, the claims of dragon-verify
# --audit N and the options after it), then dragon-check re-checks each, on every
# core (GNU parallel's recipe is the README's; xargs -P here, with no ordering
# needed). Prints one line per certificate and a summary; exit 1 if any certificate
# the checker reads ("checkable": true) is REJECTED, 2 if a tool fails.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
shift || true
cd "$root"
if [ $# -eq 0 ]; then set -- cases/*.json; fi
dir=$(mktemp -d /tmp/dragon-certs.XXXXXX)
trap 'rm -rf "$dir"' EXIT
if [ "$1" = --audit ]; then
  "$build/dragon-verify" --no-progress --certificates "$dir" "$@" > "$dir/verify.log"
  tail -1 "$dir/verify.log"
else
  "$build/dragon-verify" --no-progress --certificates "$dir" "$@" > "$dir/verify.log" || [ $? -eq 1 ]
fi
ls "$dir"/*.json > "$dir/list" 2>/dev/null || { echo "check-certificates: no certificates written" >&2; exit 2; }
xargs -P "$(nproc)" -n 1 "$build/dragon-check" < "$dir/list" > "$dir/check.log" 2>&1 || true
sort "$dir/check.log"
accepted=$(grep -c '^ACCEPTED' "$dir/check.log" || true)
unchecked=$(grep -c '^REJECTED .*: not checked:' "$dir/check.log" || true)
rejected=$(grep '^REJECTED' "$dir/check.log" | grep -vc ': not checked:' || true)
total=$(wc -l < "$dir/list")
echo "check-certificates: $total certificates, $accepted accepted, $rejected rejected, $unchecked not checked"
missing=$((total - accepted - rejected - unchecked))
[ "$missing" -eq 0 ] || echo "check-certificates: $missing certificates got no verdict (the checker did not run on them)" >&2
[ "$accepted" -eq $((total - unchecked)) ] && [ "$rejected" -eq 0 ] || exit 1
