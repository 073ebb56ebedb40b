printf 'x,y\n0,0\n1,1\n2.5,0.5\n3,-1\n4,0\n' > $TMP/wave.csv
splinekit interpolate --method bspline --degree 4 --closed --function $TMP/wave.csv -o $TMP/wave.json
splinekit eval $TMP/wave.json --at=1,5,-3,2.5,10.5,4 --boundary periodic --format csv
splinekit eval $TMP/wave.json --at=0,4,8 --derivative 3 --boundary periodic --format csv
