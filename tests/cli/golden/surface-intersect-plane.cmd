# surface intersect --plane: z = 0.5 cuts the unit sphere in one closed circle of radius
# sqrt(3)/2 = 0.866025...; the cubic B-spline's error is within the tolerance, and its
# points (printed to 5 decimals: the tolerance is 1e-6) are on that circle at z = 0.5.
splinekit surface primitive sphere -o $TMP/s.json
splinekit surface intersect $TMP/s.json --plane "0,0,0.5;0,0,1" --tolerance 1e-6 -o $TMP/cut.json
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); c = d["curves"]; m = c[0]["meta"]; print(len(c), c[0]["type"], c[0]["degree"], m["closed"], m["max_error"] <= 1e-6); json.dump(c[0], open(sys.argv[2], "w"))' $TMP/cut.json $TMP/c0.json
splinekit eval $TMP/c0.json --at 0,0.2,0.4,0.6,0.8,1 --format json | python3 -c 'import json, math, sys; print(*["%.5f %.5f" % (math.hypot(p[0], p[1]), p[2]) for p in json.load(sys.stdin)["points"]])'
