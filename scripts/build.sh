#!/usr/bin/env bash
# Configures and builds dragon into ./build (or $DRAGON_BUILD).
set -euo pipefail
cd "$(dirname "$0")/.."
B=${DRAGON_BUILD:-build}
cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build "$B" -j"$(nproc)"
