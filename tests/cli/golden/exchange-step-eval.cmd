splinekit export examples/data/bezier_cubic.json examples/data/bspline_repeated.json --to step | splinekit import - --from step --index 1 | splinekit eval - --at=0,0.5,1
