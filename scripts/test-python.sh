#!/usr/bin/env bash
# The Python package's tests: installs the Debian packages it needs (only those missing),
# builds the wheel from python/ (meson-python, offline), installs it into a fresh venv under
# build/python-venv, and runs pytest on python/tests (any failure, or no test collected, fails).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

need=(python3-mesonpy meson ninja-build pybind11-dev python3-pybind11 python3-build python3-venv
      python3-pip python3-numpy python3-scipy python3-pytest python3-hypothesis python3-dask
      python3-distributed python3-matplotlib ccache patchelf)
missing=()
for p in "${need[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "test-python: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi

py=/usr/bin/python3  # Debian's interpreter (numpy, scipy); not a pyenv python first on PATH
export CCACHE_BASEDIR="$root"
dist="$root/build/python-dist"
venv="$root/build/python-venv"
rm -rf "$dist" "$venv"
mkdir -p "$root/build"
nice -n 5 "$py" -m build --wheel --no-isolation --outdir "$dist" python/ >"$root/build/python-wheel.log" 2>&1 ||
  { tail -40 "$root/build/python-wheel.log"; echo "test-python: wheel build failed"; exit 1; }
"$py" -m venv --system-site-packages "$venv"
"$venv/bin/pip" install --no-index --no-deps --quiet "$dist"/splinekit-*.whl
# Arguments go to pytest. Test files or directories among them (relative to the project root
# or absolute) replace the default python/tests, so `scripts/test-python.sh
# python/tests/test_grids.py -k integral` runs just those.
args=()
paths=0
for a in "$@"; do
  if [[ $a != -* && -e "$root/$a" ]]; then
    args+=("$root/$a")
    paths=1
  elif [[ $a != -* && $a == /* && -e $a ]]; then
    args+=("$a")
    paths=1
  else
    args+=("$a")
  fi
done
((paths)) || args=("$root/python/tests" "${args[@]}")
cd "$root/build"  # not the source tree: the tests must import the installed package
set +e
"$venv/bin/python" -m pytest -q -p no:cacheprovider "${args[@]}"
rc=$?
set -e
if ((rc == 5)); then echo "test-python: no tests were collected"; exit 1; fi
((rc == 0)) || exit $rc

# The other documented install path: pip straight from the source tree (no wheel file), into
# a venv of its own; a smoke check that the installed module imports and agrees with SciPy.
# SPLINEKIT_PY_PIP_PATH=0 skips it (it compiles the module a second time).
if [[ ${SPLINEKIT_PY_PIP_PATH:-1} != 0 ]]; then
  venv2="$root/build/python-venv-pip"
  rm -rf "$venv2"
  "$py" -m venv --system-site-packages "$venv2"
  (cd "$root" && nice -n 5 "$venv2/bin/pip" install --no-build-isolation --no-index --no-deps \
    --quiet python/) >"$root/build/python-pip.log" 2>&1 ||
    { tail -40 "$root/build/python-pip.log"; echo "test-python: pip install python/ failed"; exit 1; }
  "$venv2/bin/python" - <<'PY'
import numpy as np, scipy.interpolate as si, splinekit
x = np.linspace(-3.0, 7.0, 41); y = np.sin(x) * 1e3 + 2e5
for bc in ("not-a-knot", "natural", "clamped", "periodic"):
    yy = y.copy()
    if bc == "periodic": yy[-1] = yy[0]
    u = np.linspace(-3.0, 7.0, 1001)
    a, b = splinekit.CubicSpline(x, yy, bc_type=bc)(u), si.CubicSpline(x, yy, bc_type=bc)(u)
    assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b)), bc
print("test-python: pip install --no-build-isolation python/ works (", splinekit.__file__, ")")
PY
fi
