# exit: 2
# message: --tolerance applies to --plane only
# no-file: $TMP/out.json
splinekit surface intersect tests/cli/data/surface_sphere.json --line "0,0,0;0,0,1" --tolerance 1e-3 -o $TMP/out.json
