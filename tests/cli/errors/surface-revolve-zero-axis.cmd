# exit: 1
# message: axis = (0, 0, 0) is zero
# no-file: $TMP/out.json
splinekit surface revolve tests/cli/data/profile_line.json --axis "0,0,0;0,0,0" -o $TMP/out.json
