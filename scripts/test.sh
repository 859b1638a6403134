#!/usr/bin/env bash
# Command 2 of the README: build (if needed) and run the test suite.
# First the C library tests under ASan+UBSan (build-asan/), then the full
# suite; the last line printed is ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
DRAGON_BUILD=build-asan bash scripts/build.sh -DDRAGON_SANITIZE=ON -DDRAGON_VERIFY=OFF
(cd build-asan && ctest --output-on-failure -L sanitize -j2)
bash scripts/build.sh
cd build && ctest --output-on-failure -LE long -j2
