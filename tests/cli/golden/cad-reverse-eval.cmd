splinekit reverse examples/data/bspline_clamped.json | splinekit eval - --at 0,1.5,3 --format csv
