#!/bin/bash
# A screenshot of the ParaView GUI with the plugin loaded and Advancing Front
# Mesher applied to Data/contraction.vtp, its Properties panel in view.
#
#   capture_paraview.sh <plugin .so> <source dir> <output dir>
#
# Runs paraview on a private Xvfb display (Debian's ParaView draws through X
# only) with fresh settings (no welcome dialog, nothing read from the user's
# own), sizes the window and widens the side panels with xdotool, and takes
# the window with ImageMagick's import. Needs Xvfb, xdotool and ImageMagick.
# The mouse positions below are those of ParaView 5.11.0 (Debian 12).
set -euo pipefail

plugin=$(realpath "$1")
source=$(realpath "$2")
output=$(realpath "$3")
here=$(dirname "$(realpath "$0")")
mkdir -p "$output"

for tool in Xvfb xdotool import convert paraview; do
  command -v "$tool" >/dev/null || { echo "capture_paraview.sh: $tool not found" >&2; exit 77; }
done

work=$(mktemp -d)
pids=()
# stop <pid>: SIGTERM, SIGKILL if still there after 5 s, then reaped.
stop() {
  kill "$1" 2>/dev/null || return 0
  (sleep 5; kill -KILL "$1" 2>/dev/null) >/dev/null 2>&1 &
  local watchdog=$!
  wait "$1" 2>/dev/null || true
  kill "$watchdog" 2>/dev/null || true
  wait "$watchdog" 2>/dev/null || true
}
# ParaView before its X server: a ParaView that loses its display exits through
# Qt's exit handlers, and a SIGTERM arriving then can deadlock in loguru's
# signal handler (malloc inside malloc), leaving the script waiting forever.
cleanup() {
  local i
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do stop "${pids[i]}"; done
  rm -rf "$work"
}
trap cleanup EXIT

# Xvfb picks a free display number itself (-displayfd): it takes the first
# whose sockets it can bind, so two scripts starting servers at once never
# share one, and it writes the number only once it accepts connections.
# -noreset: xdotool's and ParaView's short connections would otherwise reset
# the server whenever the last client leaves.
: >"$work/display"
Xvfb -displayfd 3 -noreset -screen 0 1400x1000x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
pids+=($!)
display=""
for _ in $(seq 300); do
  IFS= read -r display <"$work/display" && [ -n "$display" ] && break
  display=""
  kill -0 "${pids[0]}" 2>/dev/null || break
  sleep 0.1
done
if [ -z "$display" ]; then
  echo "capture_paraview.sh: Xvfb did not start; its log:" >&2
  cat "$work/xvfb.log" >&2
  exit 1
fi
export DISPLAY=":${display}"
unset XAUTHORITY
# ParaView's MPI start-up (hwloc's gl component) would open displays :0 to :9,
# the user's among them; it needs none.
export HWLOC_COMPONENTS="${HWLOC_COMPONENTS:+$HWLOC_COMPONENTS,}-gl"

mkdir -p "$work/config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' >"$work/config/ParaView/ParaView5.11.0.ini"
XDG_CONFIG_HOME="$work/config" XDG_RUNTIME_DIR="$work" HOME="$work" \
  PV_PLUGIN_PATH=$(dirname "$plugin") ARM_SOURCE_DIR="$source" ARM_READY_FILE="$work/ready" \
  paraview --script="$here/paraview_gui.py" >"$work/paraview.log" 2>&1 &
pids+=($!)

# The main window is the one titled "ParaView 5.11..."; wait for it and for
# the end of the startup script.
window=""
for _ in $(seq 120); do
  window=$(xdotool search --onlyvisible --name '^ParaView [0-9]' 2>/dev/null | head -n 1 || true)
  [ -n "$window" ] && [ -e "$work/ready" ] && break
  sleep 0.5
done
if [ -z "$window" ] || [ ! -e "$work/ready" ]; then
  echo "capture_paraview.sh: the ParaView window or its startup script did not finish; its log:" >&2
  cat "$work/paraview.log" >&2
  exit 1
fi
# A dialog (the welcome screen, an error) would take the mouse input.
if xdotool search --onlyvisible --name '.' 2>/dev/null | while read -r id; do
     [ "$id" != "$window" ] && xdotool getwindowname "$id"; done | grep -v '^ParaView$' | grep -q .; then
  echo "capture_paraview.sh: ParaView opened another window:" >&2
  xdotool search --onlyvisible --name '.' | while read -r id; do xdotool getwindowname "$id"; done >&2
  exit 1
fi

# A 1000 x 900 window: the picture is the window itself, at 1:1.
xdotool windowmove "$window" 0 0 windowsize "$window" 1000 900
sleep 3

# Mouse steps with pauses: Qt only follows a drag whose motion it sees.
drag() {
  xdotool mousemove "$1" "$2" sleep 0.3 mousedown 1 sleep 0.3 \
    mousemove $(( ($1 + $3) / 2 )) $(( ($2 + $4) / 2 )) sleep 0.2 \
    mousemove "$3" "$4" sleep 0.3 mouseup 1 sleep 0.5
}
click() {
  xdotool mousemove "$1" "$2" sleep 0.3 click 1 sleep 0.5
}
# Where ParaView 5.11 puts things in a 1000 x 900 window with fresh settings:
# the left dock's splitter at x = 296, the splitter between the Pipeline
# Browser and the Properties panel at y = 398. Widen the dock, give the
# Properties panel the height, show the advanced properties (the gear next to
# the search box), then Reset Camera (first button of the camera toolbar).
# A fresh X server's first pointer events reach Qt only once the pointer
# has entered the window: move it about first.
for x in 500 300 200 296; do xdotool mousemove "$x" 620 sleep 0.3; done
drag 296 620 440 620
drag 150 398 150 270
click 414 376
click 697 81
xdotool mousemove 990 890
sleep 2

import -window "$window" "$work/window.png"
# Without the status bar.
convert "$work/window.png" -crop 1000x870+0+0 +repage -strip "$output/paraview_properties.png"
echo "$output/paraview_properties.png"
