# exit: 1
# message: tolerance = 1e-12 is below what double precision can reach for data of magnitude 1e+06
printf "0,1e6\n1,1e6\n2,1e6\n3,1e6\n4,1e6\n" > $TMP/d.csv; splinekit fit --tolerance 1e-12 $TMP/d.csv -o $TMP/out.json
