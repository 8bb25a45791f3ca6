#!/usr/bin/env bash
# The issue's side-by-side measurements in one go, on one machine, each writing its own section
# of benchmark/Sweep_mesher_3/RESULTS.md (with its command and the machine):
#   - the paper's examples 1-7 (run_paper_examples.py, VTK reads every mesh back),
#   - the source-cap mesher against Gmsh's Blossom recombination,
#   - sweep_mesh against Gmsh's own structured extrusions (twist, chained twists, straight, revolve),
#   - the paper's target-cap projection against 3D affine placement + AABB closest point,
#   - the scaling of sweep_mesh on the spring from 10^4 to 10^6 hexahedra.
# Release builds in BUILD_DIR (default <root>/build-bench; needs libbenchmark-dev:
# scripts/install_dependencies.sh --with-benchmarks). Takes about 8 minutes on 2 cores.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD_DIR:-$root/build-bench}
python=/usr/bin/python3
cd "$root"
bash scripts/install_dependencies.sh --with-benchmarks
"$python" "$here/compare_cap_mesher_with_gmsh.py" --build "$build"
"$python" "$here/compare_sweep_with_gmsh_extrusion.py" --build "$build"
"$python" "$here/compare_projection_with_aabb.py" --build-dir "$build"
"$python" "$here/scaling_sweep_mesh.py" --build "$build"
"$python" "$root/examples/Sweep_mesher_3/run_paper_examples.py" \
  --sweep-mesh "$build/examples/Sweep_mesher_3/sweep_mesh" --check --write-results
echo "run_side_by_side.sh: wrote $here/RESULTS.md"
