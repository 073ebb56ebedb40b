splinekit antiderivative examples/data/bspline_clamped.json | splinekit eval - --at 0,1,3 --format csv
