# exit: 1
# message: field 'points[1]': has 2 points, but row 0 has 3
splinekit surface interpolate tests/cli/data/grid_ragged.json
