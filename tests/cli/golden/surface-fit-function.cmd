splinekit surface fit --function --degree 2,1 --control-points 3,4 tests/cli/data/grid_function.json -o $TMP/f.json
splinekit surface eval $TMP/f.json --at "0,0;2,1;4,2"
