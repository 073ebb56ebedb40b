# surface closest: the sphere of radius 2 about (1, 2, 3) is nearest to (5, 2, 3) at
# (3, 2, 3), distance 2 — on the equator (v = 1/2) at longitude 0 (u = 0).
splinekit surface primitive sphere --radius 2 --center 1,2,3 -o $TMP/s.json
splinekit surface closest $TMP/s.json --point 5,2,3
