# exit: 1
# message: height = -1 must be positive and finite
splinekit surface primitive cylinder --height -1 -o $TMP/out.json
