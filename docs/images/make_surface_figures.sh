#!/usr/bin/env bash
# The pictures of docs/surfaces_geometry.md, made by the CLI: a torus with iso-curves and a
# tessellated sphere. Usage: docs/images/make_surface_figures.sh [path/to/splinekit]
set -euo pipefail
cli=${1:-build/release/bin/splinekit}
here=$(dirname "$0")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" surface primitive torus --radius 3 --minor-radius 1 -o "$tmp/torus.json"
"$cli" surface plot "$tmp/torus.json" --iso 12 --title "torus_surface(3, 1)" -o "$here/surface_torus.svg"
"$cli" surface primitive sphere --radius 1 -o "$tmp/sphere.json"
"$cli" surface plot "$tmp/sphere.json" --iso 0 --edges --tolerance 0.01 \
  --title "tessellate(sphere_surface(1), 0.01)" -o "$here/surface_sphere_mesh.svg"
