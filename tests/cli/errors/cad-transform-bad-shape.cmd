# exit: 1
# message: transform matrix row 0 has 2 entries; a curve in 2-D needs 3
splinekit transform examples/data/bspline_clamped.json --matrix "1,0;0,1"
