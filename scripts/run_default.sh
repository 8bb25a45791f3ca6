#!/usr/bin/env bash
# Builds in Release and runs the main job: paper example 4 (elliptic loft, caps rotated by 90
# degrees). Prints the quality summary and writes output/elliptic_loft.vtu.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build/release --target sweep_elliptic_loft -j"$(nproc)" >> build.log 2>&1 || { cat build.log; exit 1; }
mkdir -p output
./build/release/examples/Sweep_mesher_3/sweep_elliptic_loft output/elliptic_loft.vtu
