#!/usr/bin/env bash
# Builds the libFuzzer targets (Clang 14, ASan + UBSan) with the fuzz preset into
# build/fuzz/bin; fuzz/CMakeLists.txt has the flags. Needs scripts/setup-fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
