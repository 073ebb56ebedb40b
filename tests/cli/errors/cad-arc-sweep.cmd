# exit: 1
# message: arc: sweep = end - start = 400 must be nonzero and at most 360 degrees in magnitude
splinekit arc --center 0,0 --radius 1 --from 0 --to 400
