# exit: 1
# message: tests/cli/data/exchange/line.stp: STEP: unsupported curve entities (only B_SPLINE_CURVE_WITH_KNOTS, its rational form and a TRIMMED_CURVE of its whole domain are read): #4 LINE, #5 CIRCLE
# no-file: $TMP/out.json
splinekit import tests/cli/data/exchange/line.stp -o $TMP/out.json
