# exit: 1
# message: tests/cli/data/exchange/dangling.stp: STEP: #7: control point 1 refers to #9, which is not defined
splinekit import tests/cli/data/exchange/dangling.stp
