splinekit export examples/data/nurbs_circle.json --to step
