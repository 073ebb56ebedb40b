# surface ruled: between the segments (0,0)-(1,0) and (1,0)-(2,1), v = 1/2 is the
# midpoint segment: at u = 1/2 ((0.5, 0) + (1.5, 0.5)) / 2 = (1, 0.25, 0).
splinekit surface ruled tests/cli/data/cad_line_a.json tests/cli/data/cad_line_b.json -o $TMP/r.json
splinekit surface eval $TMP/r.json --at "0.5,0.5;0,1"
