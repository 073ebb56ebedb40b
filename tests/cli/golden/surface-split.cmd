splinekit surface split tests/cli/data/surface_patch.json --direction v --at 0.5
