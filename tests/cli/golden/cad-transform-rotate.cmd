splinekit transform examples/data/bspline_clamped.json --matrix "0,-1,10;1,0,0" | splinekit eval - --at 0,3 --format csv
