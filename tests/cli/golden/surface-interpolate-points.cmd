splinekit surface interpolate --degree 2,3 --parameterization uniform tests/cli/data/grid_points.json
