splinekit import tests/cli/data/exchange/shape.svg
