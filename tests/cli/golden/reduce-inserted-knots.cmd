# reduce: knots inserted into a curve (which does not change it) are removed again within 1e-9.
splinekit insert-knot examples/data/bspline_clamped.json --at 0.3 -o $TMP/a.json
splinekit insert-knot $TMP/a.json --at 0.7 --times 2 -o $TMP/b.json
splinekit reduce $TMP/b.json --tolerance 1e-9
