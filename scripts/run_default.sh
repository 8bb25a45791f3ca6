#!/usr/bin/env bash
# Builds in Release and runs the main job: sweep_mesh on a bundled solid, the triangulated
# boundary of a toothed (gear-like) prism with a central hole. It finds the caps and linking
# faces, meshes the source cap, sweeps it, prints one line per stage and the quality summary,
# and writes output/toothed_prism.vtu and output/toothed_prism.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build/release --target sweep_mesh -j"$(nproc)" >> build.log 2>&1 || { cat build.log; exit 1; }
mkdir -p output
./build/release/examples/Sweep_mesher_3/sweep_mesh examples/Sweep_mesher_3/data/toothed_prism.off \
  -o output/toothed_prism.vtu --report output/toothed_prism.json
