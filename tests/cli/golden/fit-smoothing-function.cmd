# fit --smoothing S: knots chosen as SciPy's splrep(x, y, k=3, s=0.2) chooses them (the same
# knots [0 x4, 2, 3, ..., 9, 11 x4] and bit for bit the same coefficients); "meta" holds the
# residual reached.
printf "0,0\n1,1.2\n2,0.9\n3,2.1\n4,1.4\n5,3.2\n6,2.2\n7,3.9\n8,3.1\n9,4.6\n10,4.4\n11,5.8\n" > $TMP/d.csv
splinekit fit --function --degree 3 --smoothing 0.2 $TMP/d.csv
