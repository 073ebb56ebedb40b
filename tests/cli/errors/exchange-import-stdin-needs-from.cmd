# exit: 2
# message: import from stdin needs --from
splinekit import - < tests/cli/data/exchange/line.dxf
