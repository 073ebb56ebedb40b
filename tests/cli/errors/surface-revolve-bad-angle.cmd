# exit: 2
# message: --angle 400: must lie in (0, 360] degrees
# no-file: $TMP/out.json
splinekit surface revolve tests/cli/data/profile_line.json --axis "0,0,0;0,0,1" --angle 400 -o $TMP/out.json
