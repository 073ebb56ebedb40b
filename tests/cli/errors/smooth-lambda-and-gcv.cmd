# exit: 2
# message: smooth: give exactly one of --lambda L and --gcv
splinekit smooth --function --lambda 1 --gcv examples/data/noisy.csv
