# surface intersect --line: the line through the origin along (1, 1, 0) meets the unit
# sphere at -(1, 1, 0)/sqrt(2) (t = -1/sqrt(2), longitude 225 degrees: u = 5/8) and at
# (1, 1, 0)/sqrt(2) (t = 1/sqrt(2), u = 1/8), both on the equator (v = 1/2); sorted by t.
splinekit surface primitive sphere -o $TMP/s.json
splinekit surface intersect $TMP/s.json --line "0,0,0;1,1,0"
