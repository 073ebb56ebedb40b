#!/usr/bin/env bash
# Installs the peer libraries the benchmarks compare against (Debian 12), only what is
# missing (idempotent). Run as root (or with sudo available). See docs/benchmarks.md.
set -euo pipefail
# the library's own build needs first (compiler, cmake, CLI11, json, ...)
"$(dirname "$0")/setup.sh"
packages=(
  libeigen3-dev libgsl-dev libboost-dev libalglib-dev libglm-dev
  libbenchmark-dev python3-numpy python3-scipy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup-bench: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; else sudo=; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
