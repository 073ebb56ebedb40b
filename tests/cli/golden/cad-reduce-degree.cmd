splinekit elevate examples/data/bspline_clamped.json | splinekit reduce-degree - --tolerance 1e-9 | splinekit eval - --at 0,1.5,3 --format csv
