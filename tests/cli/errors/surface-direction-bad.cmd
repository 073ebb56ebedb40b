# exit: 2
# message: --direction 'w': expected u or v
splinekit surface elevate tests/cli/data/surface_patch.json --direction w
