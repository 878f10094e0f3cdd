#!/bin/bash
# ctest's pvpython.Images: renders the ParaView pictures into a scratch folder
# and checks they are written and not blank, and that the numbers in their
# labels are those of the committed pictures (docs/images/images.csv); with
# xdotool and ImageMagick, the ParaView GUI screenshot too. Everything draws
# on private Xvfb servers, never on the user's display (which may be busy,
# locked or gone): xvfb-run -a for the pvpython renders, capture_paraview.sh's
# own Xvfb for the GUI. Exit 77 (skipped) without Xvfb, as Debian's ParaView
# renders through X only.
#
#   test_images.sh <pvpython> <plugin .so> <source dir> <output dir>
set -uo pipefail

pvpython=$1
plugin=$2
source=$3
output=$4
here=$(dirname "$(realpath "$0")")

for tool in Xvfb xvfb-run; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool not found (apt-get install xvfb): the ParaView pictures need a private X server, as Debian's ParaView renders through X only"
    exit 77
  fi
done
# Nothing below may reach the user's X server by accident. ParaView's MPI
# start-up (hwloc's gl component) otherwise opens and closes displays :0 to
# :9, the user's and other tests' fresh servers among them.
unset DISPLAY XAUTHORITY
export HWLOC_COMPONENTS="${HWLOC_COMPONENTS:+$HWLOC_COMPONENTS,}-gl"

rm -rf "$output"
mkdir -p "$output"
names=(contraction_quality.png naca_leading_edge.png holes_constraints.png probe_before_after.png)
# -noreset: pvpython opens the display more than once, and a fresh Xvfb resets
# when its last client leaves, refusing the next one for a moment ("bad X
# server connection"). xvfb-run -a tries the next number when one is taken.
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$pvpython" --force-offscreen-rendering "$here/make_images.py" \
  "$plugin" "$source" "$output" || exit 1

missing=()
for tool in xdotool import convert paraview; do
  command -v "$tool" >/dev/null || missing+=("$tool")
done
if [ ${#missing[@]} -eq 0 ]; then
  bash "$here/capture_paraview.sh" "$plugin" "$source" "$output" || exit 1
  names+=(paraview_properties.png)
else
  echo "note: no GUI screenshot (missing: ${missing[*]})"
fi

"$pvpython" "$here/check_images.py" --manifest "$here/images.csv" "$output" "${names[@]}"
