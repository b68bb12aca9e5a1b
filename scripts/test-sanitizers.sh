#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer, in its own build
# directory (build-asan, -O1 -g1 -fno-omit-frame-pointer: line tables only, which halves the
# compile time of -g and still gives file:line in reports; every UBSan finding is fatal), then the
# fixed-seed fuzz batch on that build's vmsim. .ci/run calls it after scripts/test.sh.
#   scripts/test-sanitizers.sh [FUZZ_CASES [FUZZ_SEED]]    (default 1000 cases, seed 1)
# LeakSanitizer reports inside OSMesa / llvmpipe are suppressed by scripts/lsan.supp (each
# entry justified there); every other leak, and any ASan or UBSan report, fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
cases="${1:-1000}"
seed="${2:-1}"
# -Wno-maybe-uninitialized: GCC 12 warns falsely inside libstdc++'s <regex> and <functional>
# under the sanitizers' instrumentation at -O1 (std::function in std::regex's state); every
# other warning stays an error here as in the Release build.
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -Wno-maybe-uninitialized"
launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# A unity build with Ninja as in scripts/build.sh; the tests' own sources at -O0 (tests/CMakeLists.txt).
# Without the Python module: an instrumented extension would need the sanitizers' runtime
# preloaded into the interpreter; the pytest suite runs in the Release build (scripts/test.sh).
source scripts/cmake-generator.sh build-asan
cmake -S . -B build-asan "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVMSIM_WERROR=ON -DVMSIM_NO_ALLOC_TESTS=OFF -DVMSIM_PYTHON=OFF "${launcher[@]}" \
  -DCMAKE_UNITY_BUILD=ON -DVMSIM_TEST_COMPILE_OPTIONS=-O0 \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build-asan -j"$(nproc)"
echo "test-sanitizers: build done after ${SECONDS} s"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The Slurm test (orchestration, no new vmsim code path: scripts/test.sh runs it) and the small
# fuzz batch (the larger batch below runs on this build) are left out of the sanitized suite.
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --timeout 1200 -E '^(Slurm|Fuzz)\.'

echo "test-sanitizers: suite done after ${SECONDS} s"
scripts/fuzz.sh "$cases" "$seed" build-asan/vmsim
echo "test-sanitizers: fuzz batch done after ${SECONDS} s"
