# exit: 2
# message: solve: the document is a curve in 2 dimensions; give --component 0..1
splinekit solve examples/data/bspline_clamped.json --y 2
