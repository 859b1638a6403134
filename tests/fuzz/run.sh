#!/usr/bin/env bash
# Bounded libFuzzer run of the case-file loader (needs clang; not part of CI).
# New crashers land in tests/fuzz/crashers/ and are replayed by test_casefile.
set -euo pipefail
cd "$(dirname "$0")/../.."
SECS=${1:-60}
OUT=$(mktemp -d)
clang -g -O1 -fsanitize=fuzzer,address,undefined -Iinclude tests/fuzz/fuzz_casefile.c \
  src/casefile.c src/model.c src/status.c -ljansson -lm -o "$OUT/fuzz"
mkdir -p tests/fuzz/crashers
cp cases/*.json tests/fuzz/corpus/ 2>/dev/null || true
mkdir -p "$OUT/corpus_work"; "$OUT/fuzz" -max_total_time="$SECS" -max_len=4096 -artifact_prefix=tests/fuzz/crashers/ "$OUT/corpus_work" tests/fuzz/corpus 2>&1 | tail -5 || true
rm -rf "$OUT"
