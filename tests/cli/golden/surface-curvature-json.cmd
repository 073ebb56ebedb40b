splinekit surface curvature tests/cli/data/surface_sphere.json --at "0.125,0.5" --format json
