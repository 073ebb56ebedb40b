# exit: 2
# message: --weights-column weights residuals; --tolerance bounds every distance
printf "0,0,1\n1,1,1\n2,0,1\n3,1,1\n4,0,1\n" > $TMP/d.csv; splinekit fit --tolerance 0.1 --weights-column 2 $TMP/d.csv
