# exit: 1
# message: periodic interpolation of degree 5 needs at least 6 points (the last repeating the first), got 5
splinekit interpolate --method bspline --degree 5 --closed --function tests/cli/data/periodic_few.csv
