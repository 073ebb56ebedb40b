# exit: 1
# message: keys[1] = (0, 0, 0, 0) has zero norm
splinekit eval tests/cli/data/rotation_zero_key.json --at 0
