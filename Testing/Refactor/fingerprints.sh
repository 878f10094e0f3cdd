#!/bin/bash
# Fingerprints of what the project makes, for checking that a refactor
# changes no behaviour: run it on the build before and after and diff the
# two outputs (they must be identical).
#   fingerprints.sh <build dir> [source dir] > before.txt
# Prints one line per output: the Data meshes by arm_mesh (their own sizes,
# and uniform sizes on one thread and on parts), the fuzz sample's summary
# (fuzz_domains, 300 domains) and an adaptive step in both modes (pvpython).
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "${2:-$(dirname "$0")/../..}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for f in "$source"/Data/*.vtp "$source"/Data/*.poly; do
  name=$(basename "$f")
  for args in "" "--size 0.05" "--size 0.004"; do
    "$build/bin/arm_mesh" "$f" "$work/m.vtu" $args >/dev/null 2>&1 || echo "fails" >"$work/m.vtu"
    echo "$name ${args:-default} $(sha256sum <"$work/m.vtu" | cut -c1-16)"
  done
done
echo "fuzz_domains $("$build/bin/fuzz_domains" --seed 7 --count 300 --verbose 2>&1 | sha256sum | cut -c1-16)"
plugin="$build/lib/paraview-5.11/plugins/AdaptiveRemeshing/AdaptiveRemeshing.so"
if [ -f "$plugin" ] && command -v pvpython >/dev/null; then
  pvpython --force-offscreen-rendering "$(dirname "$(realpath "$0")")/adaptive_fingerprint.py" \
    "$plugin" "$source/Data" 2>/dev/null | grep '^adaptive'
fi
