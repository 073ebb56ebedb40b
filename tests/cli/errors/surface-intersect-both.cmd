# exit: 2
# message: give exactly one of --line and --plane
# no-file: $TMP/out.json
splinekit surface intersect tests/cli/data/surface_sphere.json --line "0,0,0;0,0,1" --plane "0,0,0;0,0,1" -o $TMP/out.json
