#!/usr/bin/env bash
# Installs the Debian 12 packages the build, the tests and the examples need, if missing.
set -euo pipefail
# clang and its runtime libraries: the AddressSanitizer/UBSan and libFuzzer builds of run_sanitizers.sh
needed=(cmake g++ make libcgal-dev libeigen3-dev libboost-dev libtbb-dev ccache clang libclang-rt-14-dev
        python3 python3-numpy python3-meshio python3-vtk9 python3-gmsh gmsh)
for option in "$@"; do
  case "$option" in
    --with-benchmarks) needed+=(libbenchmark-dev) ;;
    --with-doc) needed+=(doxygen) ;;
    --with-pictures) needed+=(libvtk9-dev xvfb xauth) ;; # sweep_mesh --picture (-DSWEEP_MESHER_3_WITH_VTK=ON)
    *) echo "install_dependencies.sh: unknown option $option" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${needed[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if (( ${#missing[@]} )); then
  echo "installing: ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
