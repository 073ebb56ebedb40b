# exit: 1
# message: tolerance = -1 must be positive and finite
splinekit reduce examples/data/bspline_clamped.json --tolerance=-1
