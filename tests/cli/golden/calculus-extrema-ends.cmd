printf '{"type": "ppoly", "breakpoints": [0, 1, 2], "coefficients": [[0, 1], [1, -1]]}' | splinekit extrema - --ends --format json
