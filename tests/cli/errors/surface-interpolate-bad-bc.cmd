# exit: 2
# message: --bc 'clamped': expected not-a-knot, natural or periodic (per axis: X,Y)
splinekit surface interpolate --function --bc clamped tests/cli/data/grid_function.json
