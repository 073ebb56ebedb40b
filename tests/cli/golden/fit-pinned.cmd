# fit --pinned: least squares with the ends pinned to the first and last data points (and an
# end slope of 0): the fitted curve passes through (0.1833, 0.3910) and the last row (to
# rounding: the pinned control points solve the end conditions).
splinekit fit --function --pinned --control-points 6 --end-derivative 0 examples/data/noisy.csv -o $TMP/p.json
splinekit eval $TMP/p.json --at 0.1833,9.762 --format csv
splinekit eval $TMP/p.json --at 9.762 --derivative 1 --format csv
