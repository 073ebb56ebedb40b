# exit: 2
# message: --matrix row 1
splinekit transform examples/data/bspline_clamped.json --matrix "1,0,0;0,x,0"
