# exit: 2
# message: --height does not apply to the sphere
splinekit surface primitive sphere --height 2 -o $TMP/out.json
