# exit: 1
# message: gltf export is wired by the animation branch
# no-file: $TMP/out.gltf
splinekit export examples/data/bspline_clamped.json --to gltf -o $TMP/out.gltf
