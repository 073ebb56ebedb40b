# exit: 2
# message: --tolerance is required
splinekit reduce examples/data/bspline_clamped.json
