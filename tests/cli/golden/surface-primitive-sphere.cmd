# surface primitive (issue 16): the exact NURBS sphere of radius 2 about (1, 2, 3) — 9 x 5
# control points, weights 1 and sqrt(2)/2 — and its points at the poles, the equator and
# 45 degrees of longitude, all at distance 2 from the centre.
splinekit surface primitive sphere --radius 2 --center 1,2,3 -o $TMP/s.json
splinekit surface eval $TMP/s.json --at "0,0;0,1;0,0.5;0.125,0.5;0.25,0.5" --format json
