splinekit integrate examples/data/bspline_clamped.json --from 1/3 --to=2 --exact
