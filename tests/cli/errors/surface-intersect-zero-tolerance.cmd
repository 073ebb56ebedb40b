# exit: 1
# message: tolerance = 0 must be positive and finite
# no-file: $TMP/out.json
splinekit surface intersect tests/cli/data/surface_sphere.json --plane "0,0,0;0,0,1" --tolerance 0 -o $TMP/out.json
