# exit: 2
# message: give exactly one of --knots LIST, --control-points N, --smoothing S and --tolerance T
splinekit fit --degree 1 --knots 0,0,1,1 --control-points 3 examples/data/points.csv
