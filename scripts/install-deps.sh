#!/usr/bin/env bash
# Installs every Debian 12 package that dragon's build, tests and verifier need.
# Run as root (or through sudo). Safe to run again.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends \
  build-essential cmake pkg-config unzip \
  libcgal-dev libgmp-dev libmpfr-dev libflint-arb-dev libflint-dev \
  libboost-test-dev libjansson-dev libxlsxwriter-dev libcairo2-dev libzip-dev libxml2-dev \
  chromium fonts-dejavu-core fonts-wqy-zenhei man-db parallel libmpfi-dev
