# exit: 2
# message: --tolerance 0: must be positive
splinekit surface tessellate tests/cli/data/surface_patch.json --tolerance 0 -o $TMP/m.obj
