# exit: 1
# message: weights[1] = 0 must be positive
printf "0,0,1\n1,1,0\n2,0,1\n3,1,1\n4,0,1\n" > $TMP/d.csv; splinekit fit --function --smoothing 0.1 --weights-column 2 $TMP/d.csv
