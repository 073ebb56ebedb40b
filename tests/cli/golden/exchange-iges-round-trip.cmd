splinekit export examples/data/bspline_clamped.json --to iges | splinekit import - --from iges
