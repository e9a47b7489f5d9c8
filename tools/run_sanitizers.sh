#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the libraries, physics-proc and their
# tests (no GUI processes), then ctest on it. UBSan findings fail the run.
# usage: tools/run_sanitizers.sh [BUILD_DIR]   (default build-asan/)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}
bash tools/install_deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIG_SANITIZE=ON -DRIG_BUILD_GUI=OFF
cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 -E "integration_"
