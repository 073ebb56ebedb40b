# exit: 1
# message: --at item 1: v = 2 is outside the domain [0, 1]
splinekit surface eval tests/cli/data/surface_patch.json --at "0.5,0.5;0.5,2"
