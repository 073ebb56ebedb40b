# exit: 1
# message: tests/cli/data/exchange/line.dxf: DXF: unsupported entities (only SPLINE is read): LINE
splinekit import tests/cli/data/exchange/line.dxf
