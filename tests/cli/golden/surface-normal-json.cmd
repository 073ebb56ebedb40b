splinekit surface normal tests/cli/data/surface_sphere.json --at "0.125,0.5;0.3,0;0.7,1" --format json
