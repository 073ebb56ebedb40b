# exit: 1
# message: rotation_zero.csv: line 2: quaternion (0, 0, 0, 0) has zero norm
splinekit rotation --method slerp tests/cli/data/rotation_zero.csv -o $TMP/out.json
