#!/usr/bin/env bash
# libFuzzer with AddressSanitizer and UBSan on two targets: the .poly reader
# followed by the mesher (fuzz_poly_reader) and arm::generateMesh on raw
# arrays decoded from the bytes (fuzz_mesher_bytes). Needs clang; builds in
# build-libfuzzer against ParaView's VTK as a plain VTK project.
#   run_libfuzzer.sh [seconds per target (60)] [build folder]
# Crashing inputs go to <build>/fuzz-artifacts, the grown corpora to
# <build>/fuzz-corpus; the seed corpus is Testing/Fuzz/corpus and Data/*.poly.
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
seconds="${1:-60}"
build="${2:-$src/build-libfuzzer}"
if ! command -v clang++ > /dev/null; then
  echo "clang++ is not installed: no libFuzzer run" >&2
  exit 77
fi
vtk_dir="${VTK_DIR:-$(ls -d /usr/lib/*/cmake/paraview-5.11/vtk 2> /dev/null | head -n 1)}"
cmake -S "$src" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DADAPTIVE_REMESHING_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link -DADAPTIVE_REMESHING_LIBFUZZER=ON \
  -DADAPTIVE_REMESHING_PARAVIEW=OFF "-DVTK_DIR=$vtk_dir"
cmake --build "$build" --target fuzz_mesher_bytes fuzz_poly_reader -j2
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts" "$build/fuzz-corpus/poly" "$build/fuzz-corpus/bytes"
# Two copies: a name in both folders (square_hole.poly) in one cp fails it.
cp "$src"/Testing/Fuzz/corpus/poly/*.poly "$build/fuzz-corpus/poly/"
cp "$src"/Data/*.poly "$build/fuzz-corpus/poly/"
# Byte seeds: a grid square (flags 0), the same with per-point sizes (16), a
# square with a hole and a constraint (8).
printf '\x00\x01\x00\x00\x00\x00\x40\x00\x00\x00\x40\x00\x40\x00\x40\x00\x01\x04\x02\x03\x04\x05\x20' \
  > "$build/fuzz-corpus/bytes/square"
printf '\x10\x01\x00\x00\x00\x00\x40\x00\x00\x00\x40\x00\x40\x00\x40\x00\x01\x04\x02\x03\x04\x05\x20\x10\x20\x30\x40' \
  > "$build/fuzz-corpus/bytes/square_sizes"
printf '\x08\x05\x00\x00\x00\x00\x40\x00\x00\x00\x40\x00\x40\x00\x00\x00\x40\x00\x10\x00\x10\x00\x20\x00\x10\x00\x20\x00\x20\x00\x10\x00\x20\x00\x02\x04\x02\x03\x04\x05\x04\x06\x07\x08\x09\x02\x00\x02\x20' \
  > "$build/fuzz-corpus/bytes/square_hole"
status=0
for target in fuzz_poly_reader fuzz_mesher_bytes; do
  [ "$target" = fuzz_poly_reader ] && corpus="$build/fuzz-corpus/poly"
  [ "$target" = fuzz_mesher_bytes ] && corpus="$build/fuzz-corpus/bytes"
  echo "== $target for $seconds s"
  ASAN_OPTIONS="detect_leaks=1" "$build/bin/$target" "$corpus" -max_total_time="$seconds" \
    -timeout=20 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$artifacts/$target-" 2>&1 | grep -v "^#[0-9]*\s*\(NEW\|REDUCE\|pulse\)" | tail -n 25 || status=1
done
found=$(find "$artifacts" -type f | wc -l)
echo "$found crashing or slow input(s) in $artifacts"
[ "$found" = 0 ] && [ "$status" = 0 ]
