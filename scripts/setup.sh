#!/usr/bin/env bash
# Installs what splinekit needs on Debian 12, only what is missing (idempotent). Run as root.
set -euo pipefail
packages=(
  build-essential cmake ninja-build git pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  clang clang-format clang-tidy
  clang-14 libclang-rt-14-dev ccache
  librsvg2-bin
  python3-numpy python3-scipy
  nodejs  # tests/gltf: the Khronos glTF validator (npm gltf-validator)
  libocct-data-exchange-dev python3-ezdxf  # exchange: independent STEP/IGES/DXF readers
  libocct-modeling-data-dev  # surfaces: OpenCASCADE as an independent implementation
  python3-meshio  # tests/cli/test_mesh_readback.py (surface tessellate)
)
# npm: bundled with nodesource's nodejs; Debian's nodejs needs Debian's npm (which conflicts
# with nodesource's, so it is added only when no npm is on PATH)
command -v npm >/dev/null || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; else sudo=; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
