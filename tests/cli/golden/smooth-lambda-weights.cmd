# A given lambda and a weights column (column 2, positive, not squared): the heavily
# weighted middle point is followed closely; the curve is then evaluated there.
printf "0,0,1\n1,1,1\n2,5,1000\n3,1,1\n4,0,1\n5,1,1\n" > $TMP/w.csv
splinekit smooth --function --lambda 0.5 --weights-column 2 $TMP/w.csv -o $TMP/s.json
splinekit eval $TMP/s.json --at 2 --format csv
