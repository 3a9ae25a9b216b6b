#!/usr/bin/env bash
# Builds dpmLib and its unit tests in Debug with -fsanitize=address,undefined (build-sanitize/)
# and runs them: ODR clashes, out-of-bounds access and undefined behaviour fail a test.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
build="$repo/build-sanitize"
# -O1: the unit tests run several times faster than at -O0 under the sanitizers (debug info
# and assertions kept)
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DDPM_SANITIZE=ON > "$build.log" 2>&1 \
    || { cat "$build.log"; exit 1; }
cmake --build "$build" -j "$(nproc)" > "$build.log" 2>&1 || { tail -50 "$build.log"; exit 1; }
# detect_odr_violation=2: also report ODR clashes between equally sized definitions
export ASAN_OPTIONS="detect_odr_violation=2:abort_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" -L unit --output-on-failure -j "$(nproc)"
