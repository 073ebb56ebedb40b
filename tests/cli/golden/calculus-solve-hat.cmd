printf '{"type": "ppoly", "breakpoints": [0, 1, 2, 3], "coefficients": [[0, 1], [1, 0], [1, -1]]}' | splinekit solve - --y 1 --format json
