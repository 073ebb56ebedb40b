# exit: 1
# message: x must be strictly increasing, but x[1] = 1 and x[2] = 1 (duplicate)
printf "0,0\n1,1\n1,2\n3,1\n" | splinekit smooth --function --lambda 0.1 -
