# exit: 2
# message: --closed makes a periodic B-spline (knots as SciPy's bc_type='periodic'); it conflicts with --bc-start/--bc-end and --knots
splinekit interpolate --method bspline --closed --knots 0,0,1,1 examples/data/points.csv
