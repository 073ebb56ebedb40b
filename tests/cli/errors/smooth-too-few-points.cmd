# exit: 1
# message: smoothing spline needs at least 3 points, got 2
printf "0,0\n1,1\n" | splinekit smooth --function --gcv -
