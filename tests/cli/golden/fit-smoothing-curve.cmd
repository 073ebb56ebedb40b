# fit --smoothing S on curve points: chord-length parameters and knots as SciPy's
# splprep(points.T, k=3, s=0.5) (the same knots and, to the last digit, the same control points).
splinekit fit --degree 3 --smoothing 0.5 examples/data/points.csv
