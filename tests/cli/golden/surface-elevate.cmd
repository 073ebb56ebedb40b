splinekit surface elevate tests/cli/data/surface_patch.json --direction u
