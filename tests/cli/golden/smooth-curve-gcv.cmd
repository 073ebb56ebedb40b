# A noisy planar curve (x,y rows, no --function): chord-length parameters in [0, 1], one
# lambda by GCV for both coordinates; the result evaluated at three parameters.
printf "0,0\n1,0.2\n2,-0.1\n3,0.1\n3.9,1\n4.1,2\n3.8,3\n4.2,4\n3,5.1\n2,4.8\n1,5.2\n0,5\n" > $TMP/c.csv
splinekit smooth --gcv --gcv-search log $TMP/c.csv -o $TMP/c.json
splinekit eval $TMP/c.json --at 0,0.5,1 --format csv
