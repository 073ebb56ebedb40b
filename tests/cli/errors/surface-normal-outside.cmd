# exit: 1
# message: --at item 0: v = 1.5 is outside the domain [0, 1]
splinekit surface normal tests/cli/data/surface_sphere.json --at "0.5,1.5"
