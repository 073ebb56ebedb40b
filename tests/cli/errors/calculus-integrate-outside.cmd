# exit: 1
# message: --to 7 is outside the domain [0, 3] of examples/data/bspline_clamped.json
splinekit integrate examples/data/bspline_clamped.json --to 7
