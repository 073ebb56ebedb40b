splinekit rotation --method squad tests/cli/data/rotation_keys.csv -o $TMP/r.json && splinekit eval $TMP/r.json --at 0,1,2.25,4
