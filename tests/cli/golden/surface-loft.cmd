# surface loft: three parabolas at z = 0, 1, 2 (middle control points at y = 1, 2, 1),
# degree 2 across: S(u, v_k) is section k, so at u = 1/2 the surface passes through
# (1, 0.5, 0), (1, 1, 1), (1, 0.5, 2).
splinekit surface loft tests/cli/data/loft_0.json tests/cli/data/loft_1.json tests/cli/data/loft_2.json --degree 2 -o $TMP/l.json
splinekit surface eval $TMP/l.json --at "0.5,0;0.5,0.5;0.5,1"
