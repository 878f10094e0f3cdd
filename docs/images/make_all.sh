#!/bin/bash
# Remakes every picture of docs/images:
#   make_figures.py     the benchmark plots (from bench_*.csv) and the schematics
#   make_images.py      the meshes, rendered with pvpython, and images.csv,
#                       the numbers in their labels (pvpython.Images compares)
#   capture_paraview.sh the ParaView GUI with the mesher's Properties panel
#
#   docs/images/make_all.sh [plugin .so] [output dir]
#
# The plugin defaults to the one in build/, the output to docs/images. Needs
# python3-matplotlib, and for the ParaView pictures xvfb-run and Xvfb (package
# xvfb), and xdotool and imagemagick for the GUI screenshot.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
source=$(realpath "$here/../..")
plugin=${1:-$source/build/lib/paraview-5.11/plugins/AdaptiveRemeshing/AdaptiveRemeshing.so}
output=${2:-$here}
[ -f "$plugin" ] || { echo "make_all.sh: no plugin at $plugin (build it first)" >&2; exit 1; }
mkdir -p "$output"

# Debian's matplotlib is in the system python3; another python3 may come
# first on PATH.
python=python3
if ! "$python" -c "import matplotlib" 2>/dev/null; then
  python=/usr/bin/python3
fi
"$python" "$here/make_figures.py" "$output"

# On a private Xvfb, never the user's display: the pictures do not depend on
# the desktop, and a busy or dead one does no harm (test_images.sh says why
# -noreset and HWLOC_COMPONENTS).
unset DISPLAY XAUTHORITY
export HWLOC_COMPONENTS="${HWLOC_COMPONENTS:+$HWLOC_COMPONENTS,}-gl"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  pvpython --force-offscreen-rendering "$here/make_images.py" "$plugin" "$source" "$output"
bash "$here/capture_paraview.sh" "$plugin" "$source" "$output"
