# exit: 2
# message: fit: give exactly one of --knots LIST, --control-points N, --smoothing S and --tolerance T
printf "0,0\n1,1\n2,0\n3,1\n4,0\n" > $TMP/d.csv; splinekit fit --function --smoothing 1 --control-points 4 $TMP/d.csv
