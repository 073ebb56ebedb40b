# exit: 2
# message: --lambda -1 must be >= 0
splinekit smooth --function --lambda -1 examples/data/noisy.csv
