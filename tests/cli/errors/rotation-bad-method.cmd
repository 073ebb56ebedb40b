# exit: 2
# message: --method: rotation method 'cubic' is unknown
splinekit rotation --method cubic tests/cli/data/rotation_keys.csv
