# exit: 1
# message: reduce works on non-rational curves
splinekit reduce examples/data/nurbs_circle.json --tolerance 0.01
