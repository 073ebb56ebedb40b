# exit: 1
# message: direction = (0, 0, 0) is zero
# no-file: $TMP/out.json
splinekit surface extrude tests/cli/data/cad_a.json --direction 0,0,0 -o $TMP/out.json
