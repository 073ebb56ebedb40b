# surface revolve: the segment x = 1, z in [0, 2] turned 90 degrees about the z axis is a
# quarter cylinder; at u = 1/2 (45 degrees), v = 1/2 it is (cos 45, sin 45, 1), at (1, 1)
# the end of the sweep (0, 1, 2).
splinekit surface revolve tests/cli/data/profile_line.json --axis "0,0,0;0,0,1" --angle 90 -o $TMP/s.json
splinekit surface eval $TMP/s.json --at "0.5,0.5;1,1" --format json
