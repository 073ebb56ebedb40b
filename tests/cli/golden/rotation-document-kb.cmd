splinekit rotation --method kochanek-bartels tests/cli/data/rotation_keys.csv --tension 0.5 --bias=-0.25
