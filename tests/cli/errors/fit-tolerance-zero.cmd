# exit: 1
# message: tolerance = 0 must be positive and finite
printf "0,0\n1,1\n2,0\n3,1\n4,0\n" > $TMP/d.csv; splinekit fit --tolerance 0 $TMP/d.csv
