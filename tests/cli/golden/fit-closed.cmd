splinekit fit --closed --degree 2 --control-points 4 examples/data/points.csv
