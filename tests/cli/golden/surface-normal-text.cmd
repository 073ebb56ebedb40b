splinekit surface normal tests/cli/data/surface_patch.json --at "0.5,0.5;0,0"
