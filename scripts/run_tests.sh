#!/usr/bin/env bash
# Builds the test suite with assertions enabled and runs it with ctest on CGAL's harness.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh --with-doc --with-pictures
cmake -S . -B build/tests -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON -DSWEEP_MESHER_3_WITH_VTK=ON
cmake --build build/tests -j"$(nproc)"
cd build/tests
ctest --output-on-failure -j"$(nproc)"
