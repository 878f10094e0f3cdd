#!/bin/bash
# Runs one GUI test script inside the real ParaView GUI (paraview --script)
# on a private Xvfb display, never on the user's own X or Wayland display,
# with fresh settings (a temporary HOME and XDG_CONFIG_HOME, no welcome
# dialog, no plugins from PV_PLUGIN_PATH):
#
#   run_gui_test.sh <plugin .so> <source dir> <script.py> [extra plugin .xml ...]
#
# ParaView runs gui_main.py, which runs the script (check_panels.py,
# check_workflow.py, check_python_arrays.py); the script writes its findings
# and a last line PASS or FAIL. The extra XML files are loaded as plugins
# after the .so: a proxy they define under one of the plugin's names replaces
# the plugin's, which checks a variant of the XML without touching Plugin/.
# Exits 77 (skipped) without Xvfb, a paraview GUI that starts, or PyQt5; 1
# when the script fails or ParaView runs past ARM_GUI_TIMEOUT s (default 100).
set -uo pipefail

[ $# -ge 3 ] || { echo "usage: $0 <plugin .so> <source dir> <script.py> [extra .xml ...]" >&2; exit 2; }
plugin=$(realpath "$1")
source=$(realpath "$2")
here=$(dirname "$(realpath "$0")")
script="$3"
[ -e "$script" ] || script="$here/$3"
script=$(realpath "$script")
shift 3
extra=""
for xml in "$@"; do extra="${extra:+$extra:}$(realpath "$xml")"; done
name=$(basename "$script" .py)

for tool in Xvfb paraview; do
  if ! command -v "$tool" >/dev/null; then
    echo "$name: SKIP: $tool not found (Debian packages xvfb, paraview)" >&2
    exit 77
  fi
done

work=$(mktemp -d)
xvfb_pid=""
cleanup() {
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null && wait "$xvfb_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# A display number of our own: one with no X lock file or socket, starting
# from a number spread by the process id, far from the :0, :90 and :99 that
# desktops, capture_paraview.sh and xvfb-run take. Xvfb's own search
# (-displayfd alone) walks up from :0 and, run beside other X servers and
# parallel tests, can leave a display that stops answering.
# Xvfb writes the number to fd 3 once it accepts connections; -noreset keeps
# it from resetting when its last client leaves (paraview --version, then
# paraview, connect one after the other).
start_xvfb() {
  local n=$(( 200 + $$ % 500 )) tries
  for tries in $(seq 20); do
    if [ ! -e "/tmp/.X${n}-lock" ] && [ ! -e "/tmp/.X11-unix/X${n}" ]; then
      Xvfb ":$n" -displayfd 3 -screen 0 1400x1000x24 -nolisten tcp -noreset \
        3>"$work/display" >"$work/xvfb.log" 2>&1 &
      xvfb_pid=$!
      for _ in $(seq 100); do
        [ -s "$work/display" ] && return 0
        kill -0 "$xvfb_pid" 2>/dev/null || break
        sleep 0.1
      done
      kill "$xvfb_pid" 2>/dev/null; wait "$xvfb_pid" 2>/dev/null; xvfb_pid=""
    fi
    n=$((n + 1))
  done
  return 1
}
if ! start_xvfb; then
  echo "$name: Xvfb did not start:" >&2
  cat "$work/xvfb.log" >&2
  exit 1
fi
display=":$(head -n 1 "$work/display")"

mkdir -p "$work/config/ParaView" "$work/runtime"
chmod 700 "$work/runtime"
# HWLOC_COMPONENTS=-gl: MPI's start-up (hwloc's gl component) otherwise
# opens displays :0 to :9, the user's among them.
fresh=(env -u WAYLAND_DISPLAY -u XAUTHORITY -u PV_PLUGIN_PATH -u PV_PLUGIN_CONFIG_FILE
  DISPLAY="$display" QT_QPA_PLATFORM=xcb PYTHONDONTWRITEBYTECODE=1 HWLOC_COMPONENTS=-gl
  HOME="$work" XDG_CONFIG_HOME="$work/config" XDG_RUNTIME_DIR="$work/runtime")

# The settings file is named after the full version (ParaView5.11.0.ini).
if ! version=$("${fresh[@]}" timeout 30 paraview --version 2>"$work/version.log"); then
  echo "$name: SKIP: the paraview GUI does not start on Xvfb:" >&2
  cat "$work/version.log" >&2
  exit 77
fi
version=$(grep -o '[0-9][0-9.]*[0-9]' <<<"$version" | head -n 1)
printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' \
  >"$work/config/ParaView/ParaView${version}.ini"

start=$(date +%s)
"${fresh[@]}" PYTHONPATH="$here${PYTHONPATH:+:$PYTHONPATH}" \
  ARM_PLUGIN="$plugin" ARM_SOURCE_DIR="$source" ARM_EXTRA_XML="$extra" ARM_RESULT="$work/result" \
  ARM_SCRIPT="$script" \
  timeout -k 5 "${ARM_GUI_TIMEOUT:-100}" paraview --script="$here/gui_main.py" >"$work/paraview.log" 2>&1
rc=$?
seconds=$(( $(date +%s) - start ))

[ -e "$work/result" ] && cat "$work/result"
verdict=$(tail -n 1 "$work/result" 2>/dev/null)
if [ "$rc" -eq 77 ]; then
  exit 77
elif [ "$rc" -eq 0 ] && [ "$verdict" = "PASS" ]; then
  echo "$name: passed in ${seconds} s"
  # Errors ParaView logged on the way (a filter's vtkErrorMacro, say) are
  # worth seeing even when the checks pass.
  grep -a 'ERR|' "$work/paraview.log" | sed 's/\x1b\[[0-9;]*m//g' >&2
  exit 0
fi
if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
  echo "$name: FAILED: ParaView did not finish within ${ARM_GUI_TIMEOUT:-100} s" >&2
else
  echo "$name: FAILED (paraview exit code $rc, ${seconds} s)" >&2
fi
echo "--- ParaView's output:" >&2
cat "$work/paraview.log" >&2
exit 1
