splinekit surface interpolate --function tests/cli/data/grid_function.json -o $TMP/s.json
splinekit surface eval $TMP/s.json --at "0,0;1,0.5;2.5,1.5;4,2"
