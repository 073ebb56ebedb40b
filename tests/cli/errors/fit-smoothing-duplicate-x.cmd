# exit: 1
# message: x[2] = 1
printf "0,0\n1,1\n1,0\n3,1\n4,0\n" > $TMP/d.csv; splinekit fit --function --smoothing 0.1 $TMP/d.csv
