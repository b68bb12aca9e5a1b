#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install what is missing, build, and run the
# default experiment (the 6-DOF arm tracking a circle), writing out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
./build/vmsim run configs/default.yaml --out out/default
