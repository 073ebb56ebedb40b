# exit: 1
# message: reduce_degree: lowering degree 3 to 2 moves the curve by up to
splinekit reduce-degree examples/data/bspline_clamped.json --tolerance 1e-6
