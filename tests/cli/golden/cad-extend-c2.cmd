splinekit extend tests/cli/data/cad_a.json --to 5,0 --continuity c2 | splinekit continuity - --format json
