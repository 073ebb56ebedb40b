# exit: 1
# message: 6 control points need at least as many data points, got 5
splinekit surface fit --function --control-points 6,4 tests/cli/data/grid_function.json -o $TMP/f.json
# no-file: $TMP/f.json
