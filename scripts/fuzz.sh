#!/usr/bin/env bash
# The fuzzers (tests/fuzz/): scenes (scene_fuzz_target.cpp) and the reports, sweeps and
# references strad reads back (report_fuzz_target.cpp), built with clang under ASan and UBSan
# into build-fuzz/ and run for SECONDS in all (default 45), half each, from their seeds
# (tests/fuzz/seeds/, tests/fuzz/report_seeds/). New inputs they find go to
# build-fuzz/corpus-NAME/; a crash is written to build-fuzz/ as crash-* and fails the script.
# Installs clang and libFuzzer where missing. Usage: bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds="${1:-45}"

bash scripts/install_packages.sh clang libclang-rt-14-dev

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSTRAD_FUZZ=ON -DSTRAD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target strad_fuzz_scene strad_fuzz_reports
# LSan is off: Embree objects are left unreleased on purpose after an Embree failure
# (accel/embree_device.h), and TBB keeps its workers to the end.
fuzz() {
  local name=$1 seeds=$2
  mkdir -p "build-fuzz/corpus-$name"
  ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
    "build-fuzz/tests/fuzz/strad_fuzz_$name" -max_total_time="$((seconds / 2))" -timeout=30 \
    -rss_limit_mb=3072 -artifact_prefix=build-fuzz/ -print_final_stats=1 \
    "build-fuzz/corpus-$name" "$seeds"
}
fuzz scene tests/fuzz/seeds
fuzz reports tests/fuzz/report_seeds
echo "fuzz: no crash in ${seconds} s"
