splinekit integrate examples/data/bspline_clamped.json --format json
