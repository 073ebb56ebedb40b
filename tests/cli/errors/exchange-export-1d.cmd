# exit: 1
# message: export --to iges: write_iges: curves[1]: a 1-D curve has no place in a CAD file
# no-file: $TMP/out.igs
printf '{"version":1,"type":"bspline","degree":1,"knots":[0,0,1,1],"control_points":[[0],[1]]}' > $TMP/one.json; splinekit export examples/data/bspline_clamped.json $TMP/one.json --to iges -o $TMP/out.igs
