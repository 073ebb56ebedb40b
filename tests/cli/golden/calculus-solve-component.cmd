splinekit solve examples/data/bspline_clamped.json --y 2 --component 1 --format csv
