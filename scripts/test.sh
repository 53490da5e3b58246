#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite: the release build's tests, the
# AddressSanitizer+UndefinedBehaviorSanitizer build's unit tests, and a bounded fuzzing run of
# every parser. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

echo "== release build and tests"
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$jobs" --timeout 900

echo "== sanitizer build (ASan + UBSan) and unit tests"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DL2L_SANITIZE=ON -DL2L_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="-O1" >/dev/null
cmake --build build-asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  L2L_TEST_SCALE=${L2L_ASAN_TEST_SCALE:-0.1} \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 900 -LE slow

echo "== fuzzing (${L2L_FUZZ_SECONDS:=60} s per target)"
bash scripts/fuzz.sh "$L2L_FUZZ_SECONDS"
