splinekit surface iso tests/cli/data/surface_sphere.json --direction v --at 0.5
