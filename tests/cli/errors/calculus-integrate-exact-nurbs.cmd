# exit: 2
# message: integrate --exact: examples/data/nurbs_circle.json is a NURBS (rational) curve
splinekit integrate examples/data/nurbs_circle.json --exact
