printf '0,0\n2,0.5\n3,2\n1.5,3.5\n-0.5,2\n' > $TMP/outline.csv
splinekit interpolate --method bspline --degree 3 --closed --parameterization centripetal $TMP/outline.csv
