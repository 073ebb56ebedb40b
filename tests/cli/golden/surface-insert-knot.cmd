splinekit surface insert-knot tests/cli/data/surface_patch.json --direction v --at 0.5 --times 2
