splinekit export examples/data/nurbs_circle.json --to dxf | splinekit import - --from dxf
