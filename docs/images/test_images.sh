#!/bin/bash
# ctest's pvpython.Images: renders the ParaView pictures into a scratch folder
# and checks they are written and not blank; with Xvfb, xdotool and
# ImageMagick, the ParaView GUI screenshot too. Exit 77 (skipped) without a
# display or xvfb-run, as Debian's ParaView renders through X only.
#
#   test_images.sh <pvpython> <plugin .so> <source dir> <output dir>
set -uo pipefail

pvpython=$1
plugin=$2
source=$3
output=$4
here=$(dirname "$(realpath "$0")")

# A display is used when it answers (or when xdpyinfo is not there to ask).
if [ -n "${DISPLAY:-}" ] && { ! command -v xdpyinfo >/dev/null || xdpyinfo >/dev/null 2>&1; }; then
  run=()
elif command -v xvfb-run >/dev/null; then
  run=(xvfb-run -a)
else
  echo "SKIP: no X display and no xvfb-run (apt-get install xvfb); Debian's ParaView renders through X only"
  exit 77
fi

rm -rf "$output"
mkdir -p "$output"
names=(contraction_quality.png naca_leading_edge.png holes_constraints.png probe_before_after.png)
"${run[@]}" "$pvpython" --force-offscreen-rendering "$here/make_images.py" \
  "$plugin" "$source" "$output" || exit 1

missing=()
for tool in Xvfb xdotool import convert paraview; do
  command -v "$tool" >/dev/null || missing+=("$tool")
done
if [ ${#missing[@]} -eq 0 ]; then
  bash "$here/capture_paraview.sh" "$plugin" "$source" "$output" || exit 1
  names+=(paraview_properties.png)
else
  echo "note: no GUI screenshot (missing: ${missing[*]})"
fi

"$pvpython" "$here/check_images.py" "$output" "${names[@]}"
