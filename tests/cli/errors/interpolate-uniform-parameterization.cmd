# exit: 2
# message: --parameterization does not apply to --method uniform-cubic
splinekit interpolate --method uniform-cubic --parameterization chord examples/data/points.csv
