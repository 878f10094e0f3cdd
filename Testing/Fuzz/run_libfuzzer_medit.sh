#!/usr/bin/env bash
# libFuzzer with AddressSanitizer and UBSan on the Core's Medit parser
# (fuzz_medit: any bytes as a .mesh and as a .sol, with the write-and-read
# round trip of what parses). Needs clang; builds in build-libfuzzer-medit
# against ParaView's VTK as a plain VTK project, only that target.
#   run_libfuzzer_medit.sh [seconds (60)] [build folder]
# Crashing, slow or memory-hungry inputs go to <build>/fuzz-artifacts, the
# grown corpus to <build>/fuzz-corpus/medit; the seeds are
# Testing/Fuzz/corpus/medit (FreeFEM's savemesh and savesol, meshio's and the
# writer's output in ASCII and binary, meshio's version 4 .meshb, a planar
# 3D file with every section kept or skipped).
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
seconds="${1:-60}"
build="${2:-$src/build-libfuzzer-medit}"
if ! command -v clang++ > /dev/null; then
  echo "clang++ is not installed: no libFuzzer run" >&2
  exit 77
fi
vtk_dir="${VTK_DIR:-$(ls -d /usr/lib/*/cmake/paraview-5.11/vtk 2> /dev/null | head -n 1)}"
mkdir -p "$build"
cmake -S "$src" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DADAPTIVE_REMESHING_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link -DADAPTIVE_REMESHING_LIBFUZZER=ON \
  -DADAPTIVE_REMESHING_PARAVIEW=OFF "-DVTK_DIR=$vtk_dir" > "$build/configure.log"
cmake --build "$build" --target fuzz_medit -j2
artifacts="$build/fuzz-artifacts"
corpus="$build/fuzz-corpus/medit"
mkdir -p "$artifacts" "$corpus"
cp "$src"/Testing/Fuzz/corpus/medit/* "$corpus/"
# The keywords, so that mutations reach every section.
dict="$build/medit.dict"
for k in MeshVersionFormatted Dimension Vertices Edges Triangles Corners RequiredVertices \
  Quadrilaterals Tetrahedra Ridges Normals NormalAtVertices Identifier Geometry \
  SubDomainFromGeom VertexOnGeometricEdge SolAtVertices SolAtEdges SolAtTriangles \
  SolAtTetrahedra End "# field SolAtVertices 1: " nan inf 1e308 2147483647 -2147483648; do
  printf '"%s"\n' "$k"
done > "$dict"
echo "== fuzz_medit for $seconds s"
status=0
ASAN_OPTIONS="detect_leaks=1" "$build/bin/fuzz_medit" "$corpus" -dict="$dict" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 \
  -max_len=8192 -print_final_stats=1 -artifact_prefix="$artifacts/fuzz_medit-" 2>&1 |
  grep -v "^#[0-9]*\s*\(NEW\|REDUCE\|pulse\)" | tail -n 25 || status=1
found=$(find "$artifacts" -type f | wc -l)
echo "$found crashing or slow input(s) in $artifacts"
[ "$found" = 0 ] && [ "$status" = 0 ]
