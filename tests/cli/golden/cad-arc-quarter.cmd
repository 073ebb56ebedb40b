splinekit arc --center 0,0 --radius 2 --from 0 --to 90 | splinekit eval - --at 0,0.5,1 --format csv
