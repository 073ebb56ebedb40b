# exit: 1
# message: join: continuity c2 needs degree >= 2, the curves have degree 1
splinekit join tests/cli/data/cad_line_a.json tests/cli/data/cad_line_b.json --continuity c2
