# surface primitive torus: a quarter torus (--angle 90) about the x axis; the document
# (3 x 9 control points: one 90-degree arc around the axis, a full circle around the tube).
splinekit surface primitive torus --radius 3 --minor-radius 1 --axis 1,0,0 --angle 90
