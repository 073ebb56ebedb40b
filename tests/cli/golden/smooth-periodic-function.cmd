# A periodic function sampled at 8 sites of one period T = 8 (x = 8 not repeated): periodic
# smoothing with a given lambda; values at 0 and 8 agree, 9 wraps to 1.
printf "0,0.1\n1,0.8\n2,0.9\n3,0.6\n4,-0.1\n5,-0.7\n6,-1.1\n7,-0.6\n" > $TMP/f.csv
splinekit smooth --function --closed --period 8 --lambda 0.5 $TMP/f.csv -o $TMP/f.json
splinekit eval $TMP/f.json --at 0,1,8,9 --boundary periodic --format csv
