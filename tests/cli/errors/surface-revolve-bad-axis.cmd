# exit: 2
# message: --axis '0,0,1': expected "px,py,pz;dx,dy,dz"
# no-file: $TMP/out.json
splinekit surface revolve tests/cli/data/profile_line.json --axis 0,0,1 -o $TMP/out.json
