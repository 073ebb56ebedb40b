# exit: 1
# message: radius = 0 must be positive and finite
splinekit surface primitive sphere --radius 0 -o $TMP/out.json
