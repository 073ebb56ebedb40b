# exit: 1
# message: normal = (0, 0, 0) is zero
# no-file: $TMP/out.json
splinekit surface intersect tests/cli/data/surface_sphere.json --plane "0,0,0;0,0,0" -o $TMP/out.json
