# exit: 1
# message: s = -1 must be finite and >= 0
printf "0,0\n1,1\n2,0\n3,1\n4,0\n" > $TMP/d.csv; splinekit fit --function --smoothing -1 $TMP/d.csv
