# exit: 2
# message: --closed --function needs --period T (the sites lie in [x_0, x_0 + T))
splinekit smooth --function --closed --lambda 1 examples/data/noisy.csv
