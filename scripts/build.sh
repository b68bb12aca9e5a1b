#!/usr/bin/env bash
# Configures and builds vmsim into ./build (Release, warnings are errors).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DVMSIM_WERROR=ON
cmake --build build -j"$(nproc)"
