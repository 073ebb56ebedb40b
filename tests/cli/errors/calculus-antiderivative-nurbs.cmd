# exit: 1
# message: examples/data/nurbs_circle.json: a NURBS curve has no antiderivative form
# no-file: $TMP/a.json
splinekit antiderivative examples/data/nurbs_circle.json -o $TMP/a.json
