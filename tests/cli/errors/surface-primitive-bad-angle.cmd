# exit: 2
# message: --angle 400: must lie in (0, 360] degrees
splinekit surface primitive cylinder --angle 400 -o $TMP/out.json
