# exit: 1
# message: degree = 6 must be in 1..5
printf "0,0\n1,1\n2,0\n3,1\n4,0\n5,1\n6,0\n7,1\n" > $TMP/d.csv; splinekit fit --function --degree 6 --smoothing 0.1 $TMP/d.csv
