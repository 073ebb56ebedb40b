# exit: 2
# message: --degree '3': expected two integers in [1, 25], "A,B"
splinekit surface fit --degree 3 --control-points 4,4 tests/cli/data/grid_points.json
