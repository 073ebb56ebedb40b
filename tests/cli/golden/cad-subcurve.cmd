splinekit subcurve examples/data/bspline_clamped.json --from 0.5 --to 2 | splinekit eval - --at 0.5,2 --format csv
