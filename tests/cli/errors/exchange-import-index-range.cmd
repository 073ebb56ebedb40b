# exit: 1
# message: tests/cli/data/exchange/shape.svg: --index 2 is out of range: the file has 2 curves (0..1)
# no-file: $TMP/out.json
splinekit import tests/cli/data/exchange/shape.svg --index 2 -o $TMP/out.json
