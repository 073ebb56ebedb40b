splinekit surface eval tests/cli/data/surface_patch.json --at "0.5,0.5;1,1;0.25,0.75" --format json
