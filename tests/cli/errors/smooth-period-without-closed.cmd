# exit: 2
# message: --period needs --closed
splinekit smooth --function --lambda 1 --period 3 examples/data/noisy.csv
