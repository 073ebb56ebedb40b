# exit: 1
# message: offset: distance = 3 exceeds the radius of curvature
splinekit arc --center 0,0 --radius 2 --from 0 --to 90 -o $TMP/a.json; splinekit offset $TMP/a.json --distance 3 --tolerance 1e-6 -o $TMP/o.json
