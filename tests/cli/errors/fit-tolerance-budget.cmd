# exit: 1
# message: with 5 control points, above tolerance = 0.001 (budget 5 control points)
printf "0,0\n1,0.5\n2,0.8\n3,1\n4,0.9\n5,0.6\n6,0\n7,-0.6\n8,-0.9\n9,-1\n10,-0.8\n11,-0.5\n12,0\n" > $TMP/c.csv; splinekit fit --degree 3 --tolerance 1e-3 --max-control-points 5 $TMP/c.csv -o $TMP/out.json
