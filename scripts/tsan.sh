#!/usr/bin/env bash
# ThreadSanitizer run of concurrent const evaluation (tests/property/robust_threads_test.cpp,
# the property_threads executable) with the tsan preset, build/tsan. Fails on any data race
# report (halt_on_error).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j "${JOBS:-2}"
ctest --preset tsan -j "${JOBS:-2}"
echo "tsan: concurrent const evaluation is race-free"
