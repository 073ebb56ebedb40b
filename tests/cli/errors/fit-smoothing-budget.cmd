# exit: 1
# message: the smoothing fit stopped with residual
printf "0,0\n1,1.2\n2,0.9\n3,2.1\n4,1.4\n5,3.2\n6,2.2\n7,3.9\n8,3.1\n9,4.6\n10,4.4\n11,5.8\n" > $TMP/d.csv; splinekit fit --function --smoothing 0.01 --max-knots 9 $TMP/d.csv
