# exit: 1
# message: field 'z[1]': has 3 values, but y has 4
splinekit surface interpolate --function tests/cli/data/grid_function_short_row.json
