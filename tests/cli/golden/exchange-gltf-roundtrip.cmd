printf '{"version": 1, "type": "bspline", "degree": 3, "knots": [0, 0, 0, 0, 0.5, 1, 1, 1, 1], "control_points": [[0, 0, 0], [1, 2, 0.5], [2, 2, 1], [3, 0, 1.5], [4, 1, 2]]}' > $TMP/c.json
splinekit export $TMP/c.json --to gltf -o $TMP/c.glb && splinekit import $TMP/c.glb | splinekit eval - --at 0,0.25,0.5,1
