# exit: 1
# message: <stdin>:2: weight 0 in column 2 must be positive
printf "0,0,1\n1,1,0\n2,5,1\n3,1,1\n" | splinekit smooth --function --gcv --weights-column 2 -
