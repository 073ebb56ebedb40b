splinekit arc --center 0,0 --radius 2 --from 0 --to 90 | splinekit offset - --distance 0.5 --tolerance 1e-6 | splinekit eval - --at 0,1 --format csv
