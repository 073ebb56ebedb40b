splinekit surface eval tests/cli/data/surface_patch.json --at "0.5,0.5" --derivative 1,1
