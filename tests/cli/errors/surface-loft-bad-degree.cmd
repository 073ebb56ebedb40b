# exit: 2
# message: --degree 3: must lie in 1..1 for 2 sections
# no-file: $TMP/out.json
splinekit surface loft tests/cli/data/loft_0.json tests/cli/data/loft_1.json --degree 3 -o $TMP/out.json
