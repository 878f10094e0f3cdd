#!/usr/bin/env bash
# AddressSanitizer and UBSan over the Core tests and the fuzz sample:
# configures build-asan (ADAPTIVE_REMESHING_SANITIZE=ON, RelWithDebInfo),
# builds CoreTests, CoreInvariantTests and FuzzSampleTests, and runs them.
# Any sanitizer report fails the run (UBSan does not recover; ASan stops).
#   run_sanitizers.sh [build folder (build-asan next to this repository's top)]
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$src/build-asan}"
cmake -S "$src" -B "$build" -DADAPTIVE_REMESHING_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$build" --target CoreTests CoreInvariantTests FuzzSampleTests -j2
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in CoreTests CoreInvariantTests FuzzSampleTests; do
  echo "== $t"
  rc=0
  "$build/bin/$t" --gtest_brief=1 > "$build/$t.sanitizer.log" 2>&1 || rc=$?
  tail -n 3 "$build/$t.sanitizer.log"
  if [ "$rc" != 0 ] || grep -q "ERROR: AddressSanitizer\|runtime error:\|ERROR: LeakSanitizer" "$build/$t.sanitizer.log"; then
    echo "$t: sanitizer report or test failure (exit $rc; see $build/$t.sanitizer.log)"
    status=1
  fi
done
[ "$status" = 0 ] && echo "sanitizers: clean"
exit "$status"
