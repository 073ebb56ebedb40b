# exit: 1
# message: node 'curve0': a translation channel needs a 3-D curve, got dim = 2
# no-file: $TMP/out.gltf
splinekit export examples/data/bspline_clamped.json --to gltf -o $TMP/out.gltf
