# exit: 2
# message: --component 2 is not a coordinate of a curve in 2 dimensions (0..1)
splinekit extrema examples/data/bspline_clamped.json --component 2
