# exit: 2
# message: $TMP/out.xyz: no format for the extension '.xyz'; give --to step|iges|dxf|svg|gltf
# no-file: $TMP/out.xyz
splinekit export examples/data/bspline_clamped.json -o $TMP/out.xyz
