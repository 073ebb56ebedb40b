splinekit arc --center 1,1 --radius 1 --from 0 --to 360
