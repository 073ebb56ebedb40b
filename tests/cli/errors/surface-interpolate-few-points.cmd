# exit: 1
# message: degree 5 needs at least 6 conditions (points + end derivatives), got 4 + 0
splinekit surface interpolate --degree 5,3 tests/cli/data/grid_points.json
