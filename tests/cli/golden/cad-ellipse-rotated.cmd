splinekit ellipse --center 0,0 --rx 2 --ry 1 --rotation 90 | splinekit eval - --at 0,0.25 --format csv
