# exit: 1
# message: has dim = 1; a surface needs a 2-D or 3-D curve
# no-file: $TMP/out.json
splinekit surface loft tests/cli/data/loft_0.json tests/cli/data/function_1d.json -o $TMP/out.json
