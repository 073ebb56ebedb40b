# fit --tolerance T: every point within distance T of the curve at its parameter; "meta" holds
# the max error reached and the control points used.
printf "0,0\n1,0.5\n2,0.8\n3,1\n4,0.9\n5,0.6\n6,0\n7,-0.6\n8,-0.9\n9,-1\n10,-0.8\n11,-0.5\n12,0\n" > $TMP/c.csv
splinekit fit --degree 2 --tolerance 0.05 $TMP/c.csv
