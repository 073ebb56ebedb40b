splinekit import tests/cli/data/exchange/shape.svg --index 1 --format json
