# exit: 2
# message: cannot tell the mesh format from the name
splinekit surface tessellate tests/cli/data/surface_patch.json --tolerance 0.1 -o $TMP/m.xyz
