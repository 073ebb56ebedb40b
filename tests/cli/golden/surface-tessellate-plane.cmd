# surface tessellate: a flat patch needs one cell, two triangles, at any tolerance; the OBJ
# (vertices, normals along +z, faces) on stdout.
splinekit surface primitive plane --center 0,0,1 --u-edge 2,0,0 --v-edge 0,3,0 -o $TMP/p.json
splinekit surface tessellate $TMP/p.json --tolerance 0.01 --mesh-format obj
splinekit surface tessellate $TMP/p.json --tolerance 0.01 --mesh-format ply --no-normals
