#!/usr/bin/env bash
# The playground's browser tests (web/tests): builds the wasm page (scripts/web.sh) and the
# CLI (the reference the page is compared with), installs playwright-core from web/'s lock
# and Debian's chromium when missing, and runs the tests headless. Screenshots and the
# benchmark of the drag update path land in web/test-output/.
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
[ -x /usr/bin/chromium ] || need+=(chromium)
command -v python3 >/dev/null || need+=(python3)
if [ "${#need[@]}" -gt 0 ]; then
  echo "test-web.sh: installing ${need[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi

bash scripts/web.sh

# The CLI the page is compared with: $SPLINEKIT_CLI, else the ci preset's (built earlier in
# scripts/test.sh), else the release preset's, built here when missing.
if [ -z "${SPLINEKIT_CLI:-}" ]; then
  if [ -x build/ci/bin/splinekit ]; then
    SPLINEKIT_CLI=$PWD/build/ci/bin/splinekit
  else
    if [ ! -x build/release/bin/splinekit ]; then
      command -v ccache >/dev/null && export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR="$(pwd)"
      cmake --preset release >/dev/null
      cmake --build --preset release -j2 --target splinekit_cli
    fi
    SPLINEKIT_CLI=$PWD/build/release/bin/splinekit
  fi
fi
export SPLINEKIT_CLI

# playwright-core only (no browser download: the tests drive /usr/bin/chromium)
if [ ! -f web/node_modules/playwright-core/package.json ] ||
  [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  (cd web && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
fi

cd web
node --test --test-reporter=spec tests/
