# surface extrude: the 2-D cubic (in z = 0) swept by (0, 0, 2): its control net is the
# curve's polygon at z = 0 and at z = 2 (degree 1 in v).
splinekit surface extrude tests/cli/data/cad_a.json --direction 0,0,2
