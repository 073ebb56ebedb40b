# exit: 2
# message: --point '1,2': has 2 coordinates, the surface has dim 3
splinekit surface closest tests/cli/data/surface_patch.json --point 1,2 -o $TMP/out.json
