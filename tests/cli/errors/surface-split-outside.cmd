# exit: 1
# message: along v: split parameter u = 1 must lie strictly inside (0, 1)
splinekit surface split tests/cli/data/surface_patch.json --direction v --at 1
