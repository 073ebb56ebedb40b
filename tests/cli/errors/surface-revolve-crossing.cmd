# exit: 1
# message: lies across the axis of revolution from control_points[0]: the profile crosses the axis
# no-file: $TMP/out.json
splinekit surface revolve tests/cli/data/profile_crossing.json --axis "0,0,0;0,0,1" -o $TMP/out.json
