# exit: 1
# message: axis = (0, 0, 0) is zero
splinekit surface primitive cone --axis 0,0,0 -o $TMP/out.json
