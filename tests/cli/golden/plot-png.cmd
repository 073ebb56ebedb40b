splinekit plot examples/data/bspline_clamped.json --basis -o $TMP/clamped.png && od -An -tx1 -N8 $TMP/clamped.png
