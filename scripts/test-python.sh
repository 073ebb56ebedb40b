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
nice -n 5 "$py" -m build --wheel --no-isolation --outdir "$dist" python/ >"$root/build/python-wheel.log" 2>&1 ||
  { tail -40 "$root/build/python-wheel.log"; echo "test-python: wheel build failed"; exit 1; }
"$py" -m venv --system-site-packages "$venv"
"$venv/bin/pip" install --no-index --no-deps --quiet "$dist"/splinekit-*.whl
cd "$root/build"  # not the source tree: the tests must import the installed package
set +e
"$venv/bin/python" -m pytest -q -p no:cacheprovider "$root/python/tests" "$@"
rc=$?
set -e
if ((rc == 5)); then echo "test-python: no tests were collected"; exit 1; fi
exit $rc
