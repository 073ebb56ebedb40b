splinekit surface curvature tests/cli/data/surface_patch.json --at "0.5,0.5;0.25,0.75" --format csv
