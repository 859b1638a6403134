#!/usr/bin/env bash
# Bounded libFuzzer runs of the case-file loader and of the .xlsx reader (needs
# clang; not part of CI). New crashers land in tests/fuzz/crashers/ (replayed by
# test_casefile) and tests/fuzz/workbook_crashers/ (replayed by test_workbook_replay).
set -euo pipefail
cd "$(dirname "$0")/../.."
SECS=${1:-60}
OUT=$(mktemp -d)
clang -g -O1 -fsanitize=fuzzer,address,undefined -Iinclude tests/fuzz/fuzz_casefile.c \
  src/io/casefile.c src/core/model.c src/core/status.c -I src/core -ljansson -lm -o "$OUT/fuzz"
mkdir -p tests/fuzz/crashers
cp cases/*.json tests/fuzz/corpus/ 2>/dev/null || true
mkdir -p "$OUT/corpus_work"; "$OUT/fuzz" -max_total_time="$SECS" -max_len=4096 -artifact_prefix=tests/fuzz/crashers/ "$OUT/corpus_work" tests/fuzz/corpus 2>&1 | tail -5 || true
# the .xlsx reader, seeded with small workbooks
clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -Iverify tests/fuzz/fuzz_workbook.cpp verify/workbook.cpp \
  $(pkg-config --cflags --libs libzip libxml-2.0) -o "$OUT/fuzz_wb"
mkdir -p tests/fuzz/workbook_crashers "$OUT/wb_work"
"$OUT/fuzz_wb" -max_total_time="$SECS" -max_len=65536 -artifact_prefix=tests/fuzz/workbook_crashers/ "$OUT/wb_work" \
  tests/fuzz/workbook_corpus 2>&1 | tail -5 || true
rm -rf "$OUT"
