#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS (default 60) from its seed
# corpus; fails on any crash, leak or sanitizer report.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DL2L_FUZZ=ON \
  -DL2L_TESTS=OFF -DL2L_BENCH=OFF -DL2L_SANITIZE=ON -DCMAKE_CXX_COMPILER=clang++ >/dev/null
targets_src=(tests/fuzz/fuzz_*.cc)
names=()
for f in "${targets_src[@]}"; do names+=("$(basename "$f" .cc)"); done
cmake --build build-fuzz -j "$(nproc)" --target "${names[@]}"
shopt -s nullglob
targets=(build-fuzz/tests/fuzz/fuzz_*)
if [ ${#targets[@]} -eq 0 ]; then
  echo "no fuzz targets built"
  exit 0
fi
for t in "${targets[@]}"; do
  name=$(basename "$t")
  seeds="tests/fuzz/corpus/${name#fuzz_}"
  work=$(mktemp -d)
  [ -d "$seeds" ] && cp -r "$seeds"/. "$work"/
  echo "-- $name for ${seconds}s"
  "$t" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 "$work" 2>"build-fuzz/$name.log" || {
      tail -50 "build-fuzz/$name.log"; echo "FUZZ FAILURE in $name"; exit 1; }
  grep -E "stat::number_of_executed_units" "build-fuzz/$name.log" || true
  rm -rf "$work"
done
