# exit: 1
# message: field 'control_points[1]': has 1 points, but row 0 has 2
splinekit surface eval tests/cli/data/surface_ragged.json --at "0.5,0.5"
