#!/usr/bin/env bash
# Random valid and bad mesher inputs from any seed, any count; every failing
# case is kept as a file in the output folder, which `fuzz_domains --replay`
# runs again.
#   run_fuzz.sh [count (1000)] [seed (1)] [output folder (fuzz-failures)] [build folder]
# The build folder (default: build-fuzz next to this repository's top) is
# configured and fuzz_domains built there in Release when missing.
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
count="${1:-1000}"
seed="${2:-1}"
out="${3:-fuzz-failures}"
build="${4:-$src/build-fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" --target fuzz_domains -j2
mkdir -p "$out"
status=0
"$build/bin/fuzz_domains" --seed "$seed" --count "$count" --bad-count "$count" --out "$out" || status=$?
kept=$(find "$out" -name '*.case' | wc -l)
echo "kept $kept failing case file(s) in $out (replay: $build/bin/fuzz_domains --replay $out/*.case)"
exit "$status"
