#!/usr/bin/env bash
# Configures and builds vmsim into ./build (Release, warnings are errors).
# A unity build (CMake batches of 8 sources per translation unit): the Eigen, gtest, yaml-cpp
# and JSON headers are parsed once per batch instead of once per file (what it saves on a
# fresh 2-core build is in docs/reliability.md, CI). For editing, a build of your own without
# it rebuilds one file instead of its batch:
#   cmake -S . -B build-dev -DCMAKE_BUILD_TYPE=Release && cmake --build build-dev -j
# Ninja where it is installed (scripts/install-deps.sh installs it): it compiles an object as
# soon as its sources are there, where Make waits for each library target to be linked before
# starting the next one's, leaving a core idle behind each library's last big file. An existing
# build directory keeps the generator it was configured with.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/cmake-generator.sh
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DVMSIM_WERROR=ON -DCMAKE_UNITY_BUILD=ON
cmake --build build -j"$(nproc)"
