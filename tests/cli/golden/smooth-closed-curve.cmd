# A noisy closed curve (12 points of a rounded square, the first not repeated): periodic
# smoothing with lambda by GCV (log search); the curve closes, so parameters 0 and 1 give the
# same point, and --boundary periodic wraps 1.25 to 0.25.
printf "0,0\n1,0.1\n2,-0.1\n3,0.1\n3.1,1\n2.9,2\n3,3\n2,3.1\n1,2.9\n0,3\n-0.1,2\n0.1,1\n" > $TMP/c.csv
splinekit smooth --closed --gcv --gcv-search log $TMP/c.csv -o $TMP/c.json
splinekit eval $TMP/c.json --at 0,0.25,1,1.25 --boundary periodic --format csv
