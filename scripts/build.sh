#!/usr/bin/env bash
# Configures and builds vmsim into ./build (Release, warnings are errors).
# A unity build (CMake batches of 8 sources per translation unit): the Eigen, gtest, yaml-cpp
# and JSON headers are parsed once per batch instead of once per file (what it saves on a
# fresh 2-core build is in docs/reliability.md, CI). For editing, a build of your own without
# it rebuilds one file instead of its batch:
#   cmake -S . -B build-dev -DCMAKE_BUILD_TYPE=Release && cmake --build build-dev -j
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DVMSIM_WERROR=ON -DCMAKE_UNITY_BUILD=ON
cmake --build build -j"$(nproc)"
