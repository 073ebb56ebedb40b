splinekit rotation --method slerp tests/cli/data/rotation_keys.csv -o $TMP/r.json && splinekit eval $TMP/r.json --at 0.25,0.75 --derivative 1 --format json
