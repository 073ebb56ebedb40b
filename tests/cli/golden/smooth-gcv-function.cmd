# Smoothing noisy function data with lambda chosen by GCV (SciPy 1.10's search): "meta" holds
# the lambda used, the GCV value, the degrees of freedom tr(A) and the weighted residual.
# SciPy's make_smoothing_spline on these data chooses lambda = 0.3640869 (2.7e-5 relative
# away: its GCV values carry rounding from near-duplicate x, h = 0.0026, so its last steps
# differ); the GCV here is lower (0.07592506469131693 against 0.07592506469193243 at SciPy's
# lambda), and the scale-free search (--gcv-search log) finds 0.3640768 as well.
splinekit smooth --function --gcv examples/data/noisy.csv
