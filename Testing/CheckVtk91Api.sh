#!/usr/bin/env bash
# Compiles the VTK classes and their glue, tests and example against VTK 9.1's
# headers (Debian 12's libvtk9-dev), so the version guards' 9.1 branches are
# checked although the build itself uses ParaView 5.11's VTK 9.2. libvtk9-dev
# cannot be installed beside python3-paraview, so its package is downloaded and
# unpacked into the work folder instead (once; kept for later runs).
# Syntax and semantics only (-fsyntax-only): nothing is linked against 9.1.
# Usage: CheckVtk91Api.sh <source dir> <build dir of the Filters module> <work dir> <c++ compiler>
# Exit 77 (skipped) when the package cannot be downloaded.
set -euo pipefail
src=$1 module_build=$2 work=$3 cxx=$4
headers="$work/root/usr/include/vtk-9.1"
mkdir -p "$work"
if [ ! -f "$headers/vtkVersionMacros.h" ]; then
  rm -rf "$work/root" "$work"/*.deb
  if ! (cd "$work" && apt-get download -qq libvtk9-dev 2>/dev/null); then
    echo "SKIPPED: could not download libvtk9-dev (VTK 9.1's headers)"
    exit 77
  fi
  dpkg-deb -x "$work"/libvtk9-dev_*.deb "$work/root"
fi
grep -q "define VTK_MINOR_VERSION 1$" "$headers/vtkVersionMacros.h" || {
  echo "$headers is not VTK 9.1"; exit 1; }
# The module's export header as VTK 9.1's module system writes it: 9.2's adds
# an include of vtkABINamespace.h, which 9.1 does not have.
mkdir -p "$work/gen"
grep -v "vtkABINamespace.h\|Include ABI Namespace" \
  "$module_build/AdaptiveRemeshingFiltersModule.h" > "$work/gen/AdaptiveRemeshingFiltersModule.h"
status=0
for f in "$src"/Filters/vtk*.cxx "$src"/Filters/Private/*.cxx "$src"/Testing/Cxx/Test{AdvancingFrontMesher,TrianglePolyReader,SegmentTreeCellLocator,SegmentTreeProbeFilter}.cxx \
  "$src"/Testing/Cxx/SquareMeshes.cxx "$src"/Examples/Cxx/*.cxx; do
  if "$cxx" -std=c++17 -fsyntax-only -Wno-deprecated-declarations -I"$work/gen" -I"$headers" \
    -I"$src/Filters" -I"$src/Filters/Core" -I"$src/Testing/Cxx" -DARM_DATA_DIR='"."' "$f"; then
    echo "ok   ${f#"$src"/}"
  else
    echo "FAIL ${f#"$src"/}"
    status=1
  fi
done
exit $status
