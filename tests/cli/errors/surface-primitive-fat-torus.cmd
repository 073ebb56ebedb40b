# exit: 1
# message: minor_radius = 2 must be below major_radius = 1
splinekit surface primitive torus --radius 1 --minor-radius 2 -o $TMP/out.json
