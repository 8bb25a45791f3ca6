#!/usr/bin/env bash
# Installs the package from BUILD_DIR into a scratch prefix, then configures, builds and runs a
# consumer project that uses find_package(Sweep_mesher_3).
set -euo pipefail
build_dir=$1; consumer_source=$2; scratch=$3
rm -rf "$scratch"; mkdir -p "$scratch"
cmake --install "$build_dir" --prefix "$scratch/prefix" > "$scratch/install.log"
test -f "$scratch/prefix/include/CGAL/Sweep_mesher_3.h"
cmake -S "$consumer_source" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" -DCMAKE_BUILD_TYPE=Release > "$scratch/configure.log"
cmake --build "$scratch/build" > "$scratch/build.log"
"$scratch/build/consumer"
