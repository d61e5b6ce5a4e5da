#!/usr/bin/env bash
# Installs strad's Debian packages where missing (the build's, and Snakemake and matplotlib for
# the workflow and its plots) and builds Release into build/: every target, or those named
# (`setup.sh strad`, the main job's, skips the tests, benchmarks and fuzzers).
# Run by the README's commands; safe to run again.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install_packages.sh cmake g++ make libembree-dev libglm-dev nlohmann-json3-dev \
  libtinyobjloader-dev catch2 libtbb-dev libbenchmark-dev libpng-dev
# script(1), which gives tests/cli_test.cpp's progress test a terminal.
bash scripts/install_packages.sh bsdutils
# The workflow's (workflow/Snakefile) and scripts/paper_report's, without the many packages
# they only recommend.
bash scripts/install_packages.sh --no-install-recommends snakemake python3-matplotlib

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" ${1:+--target "$@"}
