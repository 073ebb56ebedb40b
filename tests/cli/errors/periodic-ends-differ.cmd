# exit: 1
# message: periodic data must end where they start, but y[0][0] = 0 and y[3][0] = 2
splinekit interpolate --method bspline --closed --function tests/cli/data/periodic_ends_differ.csv
