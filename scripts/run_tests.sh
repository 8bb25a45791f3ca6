#!/usr/bin/env bash
# Builds the test suite with assertions enabled, runs the sanitizer builds (run_sanitizers.sh),
# then the test suite with ctest on CGAL's harness.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh --with-doc --with-pictures
cmake -S . -B build/tests -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON -DSWEEP_MESHER_3_WITH_VTK=ON
cmake --build build/tests -j"$(nproc)"
# AddressSanitizer + UBSan builds of the reader (fuzzed for 60 s) and of sweep_mesh on one solid.
bash scripts/run_sanitizers.sh
cd build/tests
ctest --output-on-failure -j"$(nproc)"
