#!/usr/bin/env bash
# Command 2 of the README: build (if needed) and run the test suite.
# First the C library's and the verifier's fast tests under ASan+UBSan
# (build-asan/, label "sanitize"), then the full suite without the long
# certifications; the last line printed is ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
DRAGON_BUILD=build-asan bash scripts/build.sh -DDRAGON_SANITIZE=ON -DDRAGON_VERIFY=ON
(cd build-asan && ctest --output-on-failure -L sanitize -j2)
bash scripts/build.sh
cd build && ctest --output-on-failure -LE long -j2
