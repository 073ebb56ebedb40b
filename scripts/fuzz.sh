#!/usr/bin/env bash
# Fuzzing wrapper: installs the toolchain if needed, then runs fuzz/run.sh (every target for
# FUZZ_SECONDS, default 30). `scripts/fuzz.sh TARGET [libFuzzer args...]` runs one target
# without a time limit, growing a scratch copy of its corpus (Ctrl-C to stop).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup-fuzz.sh"
if [[ $# -eq 0 ]]; then exec "$root/fuzz/run.sh"; fi
t=$1; shift
out=$root/build/fuzz/bin
(cd "$root" && cmake --preset fuzz >/dev/null && cmake --build --preset fuzz)
work=$(mktemp -d /tmp/splinekit-fuzz-$t.XXXXXX)
cp "$root/fuzz/corpus/$t"/* "$work/"
echo "corpus: $work (merge new inputs with: $out/$t -merge=1 $root/fuzz/corpus/$t $work)"
exec "$out/$t" -timeout=10 -rss_limit_mb=2048 -max_len=4096 "$@" "$work"
