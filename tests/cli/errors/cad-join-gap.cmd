# exit: 1
# message: join: the ends do not meet: a ends at (3, 0), b starts at (3.5, 0) (largest coordinate gap 0.5 > tolerance = 0.001)
splinekit join tests/cli/data/cad_a.json tests/cli/data/cad_b_far.json --tolerance 1e-3
