#!/bin/bash
# The L-shape convergence with FreeFEM side by side, measured in the same run:
#   1. the example's uniform mesh of size 0.05 written as a FreeFEM .msh
#      (write_lshape_msh.py) and its error computed by lshape_adapt.edp, which
#      must agree with the example's own routine (to 0.1%);
#   2. lshape_adapt.edp: FreeFEM's uniform sequence and 6 isotropic adaptmesh
#      steps for about 400, 1,600 and 6,400 nodes, into a CSV;
#   3. Examples/Python/lshape_convergence.py with --freefem that CSV, writing
#      the plot and the numbers of both (convergence.png, convergence.csv).
#
#   Testing/Benchmarks/FreeFem/run_lshape.sh [plugin .so] [output dir]
#
# The plugin defaults to the one in build/, the output to docs/images.
# FreeFEM's own CSV is temporary; its rows go into convergence.csv as the
# sequences freefem_uniform and freefem_adaptive. About 3 minutes on two
# cores.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
source=$(realpath "$here/../../..")
plugin=${1:-$source/build/lib/paraview-5.11/plugins/AdaptiveRemeshing/AdaptiveRemeshing.so}
output=${2:-$source/docs/images}
[ -f "$plugin" ] || { echo "run_lshape.sh: no plugin at $plugin (build it first)" >&2; exit 1; }
command -v FreeFem++ >/dev/null || { echo "run_lshape.sh: FreeFem++ is not installed" \
  "(Debian package freefem++); lshape_convergence.py without --freefem plots the quoted" \
  "numbers" >&2; exit 1; }
mkdir -p "$output"
output=$(realpath "$output")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== the error routine on the example's uniform mesh (size 0.05)"
pvpython --force-offscreen-rendering "$here/write_lshape_msh.py" "$plugin" "$work/uniform.msh" \
  0.05 | tee "$work/example.txt"
(cd "$work" && FreeFem++ -nw -ns -v 0 "$here/lshape_adapt.edp" -check "$work/uniform.msh" \
  -sequences 0) | grep '^check:' | tee "$work/check.txt"
python3 - "$work/example.txt" "$work/check.txt" <<'EOF'
import re
import sys

ours = float(re.search(r"\|e\|_1 = (\S+)", open(sys.argv[1]).read().splitlines()[-1]).group(1))
theirs = float(re.search(r"\|e\|_1 = (\S+)", open(sys.argv[2]).read()).group(1))
if abs(ours - theirs) > 1e-3 * ours:
    sys.exit("run_lshape.sh: FreeFEM's error %.6g and the example's %.6g differ on the same mesh"
             % (theirs, ours))
print("same mesh, same error: FreeFEM %.6g, the example %.6g" % (theirs, ours))
EOF

echo "== FreeFEM: uniform meshes and adaptmesh"
(cd "$work" && FreeFem++ -nw -ns -v 0 "$here/lshape_adapt.edp" -csv "$work/freefem.csv")

echo "== the example, with FreeFEM's numbers"
pvpython --force-offscreen-rendering "$source/Examples/Python/lshape_convergence.py" "$plugin" \
  "$output/convergence.png" --csv "$output/convergence.csv" --freefem "$work/freefem.csv"
