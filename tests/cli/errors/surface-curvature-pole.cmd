# exit: 1
# message: --at item 1: the surface is degenerate at (u, v) = (0.3, 1)
splinekit surface curvature tests/cli/data/surface_sphere.json --at "0.3,0.5;0.3,1"
