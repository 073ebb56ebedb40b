# exit: 1
# message: tests/cli/data/exchange/unclosed.stp: STEP: line 6, column 33: expected ',' or ')', got ';'
splinekit import tests/cli/data/exchange/unclosed.stp
