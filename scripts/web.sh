#!/usr/bin/env bash
# Builds the playground (docs/playground.md): the splinekit core compiled to WebAssembly with
# Debian's emscripten (web/src/bindings.cpp, the only file that calls the library) and the
# static page, into build/web. Open build/web/index.html from the folder, or serve it:
#   python3 -m http.server -d build/web 8000
# Installs what it needs (Debian packages, the npm lock of web/) when missing; rebuilds only
# what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
out=build/web
obj=build/web-obj

need=()
command -v em++ >/dev/null || need+=(emscripten)
command -v node >/dev/null || need+=(nodejs)
command -v npm >/dev/null || need+=(npm)
[ -d /usr/share/nodejs/acorn ] || need+=(node-acorn)
[ -f /usr/include/nlohmann/json.hpp ] || need+=(nlohmann-json3-dev)
[ -f /usr/include/fmt/format.h ] || need+=(libfmt-dev)
if [ "${#need[@]}" -gt 0 ]; then
  echo "web.sh: installing ${need[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
# em++ at -O1 and above runs Debian's acorn, which node does not look for by itself.
export NODE_PATH=/usr/share/nodejs

mkdir -p "$out" "$obj/inc"
# Only the two header libraries of the CLI's document reader, not all of /usr/include.
ln -sfn /usr/include/nlohmann "$obj/inc/nlohmann"
ln -sfn /usr/include/fmt "$obj/inc/fmt"

flags=(-std=c++20 -O2 -fwasm-exceptions -DFMT_HEADER_ONLY -include web/src/compat.hpp -Iinclude -Iapps/cli -isystem "$obj/inc")
sources=(web/src/bindings.cpp apps/cli/io/input.cpp apps/cli/io/numbers.cpp
  apps/cli/io/points.cpp apps/cli/io/document.cpp)
objects=()
for src in "${sources[@]}"; do
  o="$obj/$(echo "$src" | tr / _).o"
  objects+=("$o")
  # rebuild when the source, a library header, the CLI's io headers or this script are newer
  if [ ! -f "$o" ] || [ -n "$(find "$src" include apps/cli/io web/src/compat.hpp scripts/web.sh -newer "$o" -print -quit)" ]; then
    echo "web.sh: em++ $src"
    nice -n 5 em++ "${flags[@]}" -c "$src" -o "$o" &
  fi
done
wait
js="$out/splinekit.js"
if [ ! -f "$js" ] || [ -n "$(find "${objects[@]}" -newer "$js" -print -quit)" ]; then
  echo "web.sh: linking $js"
  # One file (the wasm inlined) and a classic script: the page also works from file://.
  nice -n 5 em++ -O2 -fwasm-exceptions --bind "${objects[@]}" -o "$js" \
    -sMODULARIZE=1 -sEXPORT_NAME=createSplinekit -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1 \
    -sENVIRONMENT=web,node --closure=0
fi
cp web/static/* "$out/"
echo "web.sh: $root/$out/index.html"
