# exit: 1
# message: degree 3 needs at least 4 data points, got 3
printf "0,0\n1,1\n2,0\n" > $TMP/d.csv; splinekit fit --function --smoothing 0.1 $TMP/d.csv
