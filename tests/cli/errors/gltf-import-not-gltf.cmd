# exit: 1
# message: rotation_keys.csv: invalid JSON
splinekit gltf import tests/cli/data/rotation_keys.csv
