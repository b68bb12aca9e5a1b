#!/usr/bin/env bash
# Fuzzes vmsim's inputs: scripts/fuzz.sh [N [SEED [VMSIM]]] runs N mutated configs, sweep files
# and DH tables (default 1000, seed 1, ./build/vmsim) on all cores and exits non-zero if any
# case failed (tests/fuzz/fuzz.py says what is asserted). CI runs a fixed-seed batch on the
# sanitizer build (.ci/run); docs/reliability.md has the figures of the large runs.
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-1000}"
seed="${2:-1}"
vmsim="${3:-build/vmsim}"
exec /usr/bin/python3 tests/fuzz/fuzz.py --vmsim "$vmsim" --cases "$n" --seed "$seed" --jobs "$(nproc)"
