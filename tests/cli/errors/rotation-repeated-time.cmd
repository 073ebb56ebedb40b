# exit: 1
# message: rotation_repeated_t.csv: line 3: t = 1 is not greater than the previous key's t = 1
splinekit rotation --method catmull-rom tests/cli/data/rotation_repeated_t.csv -o $TMP/out.json
