# exit: 1
# message: x is not equally spaced: x[1] = 1 but x[0] + 1 h = 1.1666666666666667
splinekit interpolate --method uniform-cubic --function examples/data/points.csv
