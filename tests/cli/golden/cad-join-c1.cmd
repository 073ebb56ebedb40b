splinekit join tests/cli/data/cad_a.json tests/cli/data/cad_b.json --continuity c1
