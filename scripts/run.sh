#!/usr/bin/env bash
# Command 1 of the README: install the packages, build, and run the main job:
# dragon-verify over every claim file in cases/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/dragon-verify cases/*.json
