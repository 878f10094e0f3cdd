#!/bin/bash
# One adaptive step, this project's against FreeFEM's adaptmesh, in the same
# run: BenchAdaptiveStep (vtkAdaptiveRemesher, whole domain) and
# adaptive_step.edp (isotropic adaptmesh, then u interpolated onto the new
# mesh) on the same case, at 1e5 and 1e6 triangles unless other counts are
# given. For each count FreeFEM's err is searched once (a few adaptmesh tries
# from the same old mesh), then the two programs run REPEATS times (default
# 3), interleaved, and the table takes the median CPU seconds of each, with
# the smallest angle and the mean quality 2r/R of the meshes of the last run.
#
#   Testing/Benchmarks/FreeFem/run_adaptive_step.sh [build dir] [count ...]
#
# The build dir (default build/) needs BenchAdaptiveStep:
#   cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DADAPTIVE_REMESHING_BENCHMARKS=ON
#   cmake --build build -j2 --target BenchAdaptiveStep
# Every program's output goes to <build dir>/adaptive_step_freefem.log.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
source=$(realpath "$here/../../..")
build=$(realpath "${1:-$source/build}")
shift || true
counts=("$@")
[ ${#counts[@]} -gt 0 ] || counts=(100000 1000000)
repeats=${REPEATS:-3}

bench=$build/bin/BenchAdaptiveStep
[ -x "$bench" ] || { echo "run_adaptive_step.sh: no $bench (configure with" \
  "-DADAPTIVE_REMESHING_BENCHMARKS=ON and build BenchAdaptiveStep)" >&2; exit 1; }
command -v FreeFem++ >/dev/null || { echo "run_adaptive_step.sh: FreeFem++ is not installed" \
  "(Debian package freefem++)" >&2; exit 1; }

# mesh_quality.py needs numpy: Debian's is in the system python3, and another
# python3 may come first on PATH.
python=python3
"$python" -c "import numpy" 2>/dev/null || python=/usr/bin/python3

log=$build/adaptive_step_freefem.log
: > "$log"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
results=$work/results

# "RESULT a=1 b=2" from a program's output, prefixed with what ran.
record() {
  local label=$1 output=$2
  cat "$output" >> "$log"
  local line
  line=$(grep '^RESULT ' "$output" | tail -n 1) || {
    echo "run_adaptive_step.sh: $label gave no RESULT line (see $log)" >&2; exit 1; }
  echo "$label ${line#RESULT }" >> "$results"
}

freefem() {
  (cd "$work" && FreeFem++ -nw -ns -v 0 "$here/adaptive_step.edp" "$@") > "$work/out" 2>&1 || {
    cat "$work/out" >> "$log"
    echo "run_adaptive_step.sh: FreeFem++ failed (see $log)" >&2; exit 1; }
}

load_start=$(cut -d ' ' -f 1-3 /proc/loadavg)
err=0
last=0
for n in "${counts[@]}"; do
  echo "== $n triangles: FreeFEM's err for about $n" | tee -a "$log"
  # The err found at the last count, scaled as 1/N, is the first guess (0:
  # the .edp's own).
  guess=0
  [ "$last" = 0 ] || guess=$(python3 -c "print($err * $last / $n)")
  freefem -n "$n" -err "$guess" -tol 0.03
  grep '^try ' "$work/out"
  record "search n=$n" "$work/out"
  err=$(sed -n 's/.* err=\([^ ]*\).*/\1/p' "$work/out" | tail -n 1)
  for r in $(seq "$repeats"); do
    echo "== $n triangles, run $r of $repeats" | tee -a "$log"
    "$bench" "$n" > "$work/out" 2>&1 || {
      cat "$work/out" >> "$log"
      echo "run_adaptive_step.sh: BenchAdaptiveStep failed (see $log)" >&2; exit 1; }
    record "ours n=$n run=$r" "$work/out"
    freefem -n "$n" -err "$err" -tries 1 -save "$work/new.msh"
    record "freefem n=$n run=$r" "$work/out"
    # The quality of FreeFEM's new mesh (written after its timings).
    "$python" "$here/mesh_quality.py" "$work/new.msh" > "$work/quality"
    sed -i "\$s/\$/ $(cat "$work/quality")/" "$results"
  done
  last=$n
done

field() { lscpu | sed -n "s/^$1: *//p" | head -n 1; }
machine="$(field 'Model name') (family $(field 'CPU family'), model $(field 'Model'),"
machine="$machine BogoMIPS $(field 'BogoMIPS')), $(nproc) cores"
load_end=$(cut -d ' ' -f 1-3 /proc/loadavg)
python3 - "$results" "$machine" "$repeats" "$load_start" "$load_end" <<'EOF'
import statistics
import sys

path, machine, repeats, load_start, load_end = sys.argv[1:]
runs = {}
for line in open(path):
    fields = line.split()
    label = fields[0]
    keys = dict(f.split("=", 1) for f in fields[1:])
    if label == "search":
        continue
    runs.setdefault((int(keys["n"]), label), []).append(keys)


def median(rows, key):
    return statistics.median(float(r[key]) for r in rows)


print()
print("Machine: %s; shared: load average %s at the start, %s at the end"
      % (machine, load_start, load_end))
print("CPU seconds, median of %s interleaved runs; triangles/s = triangles made / seconds;"
      % repeats)
print("ours / FreeFEM = our triangles/s over FreeFEM's.")
print()
print("| triangles asked | old mesh | program | triangles made | vertices | min angle "
      "| mean 2r/R | CPU s | triangles/s | ours / FreeFEM |")
print("|---|---|---|---|---|---|---|---|---|---|")
notes = []
for n in sorted({n for n, _ in runs}):
    ours, ff = runs[(n, "ours")], runs[(n, "freefem")]
    made = int(ours[-1]["triangles"])
    ff_made = int(ff[-1]["triangles"])
    step = median(ours, "cpu_seconds")
    wall = median(ours, "seconds")
    transfer_share = statistics.median(
        float(r["transfer_seconds"]) / float(r["seconds"]) for r in ours)
    adapt = median(ff, "adaptmesh_seconds")
    interp = median(ff, "interpolation_seconds")
    whole = statistics.median(
        float(r["adaptmesh_seconds"]) + float(r["interpolation_seconds"]) for r in ff)
    rate = made / step
    print("| %s | %s | vtkAdaptiveRemesher (size field, mesh, transfer) | %s | %s | %.1f | %.4f "
          "| %.2f | %s | %.2f |"
          % (f"{n:,}", f"{int(ours[-1]['old_triangles']):,}", f"{made:,}",
             f"{int(ours[-1]['vertices']):,}", float(ours[-1]["min_angle"]),
             float(ours[-1]["mean_quality"]), step, f"{rate:,.0f}", rate / (ff_made / whole)))
    print("| | %s | FreeFEM adaptmesh + u interpolated | %s | %s | %.1f | %.4f | %.2f | %s | |"
          % (f"{int(ff[-1]['old_triangles']):,}", f"{ff_made:,}", f"{int(ff[-1]['vertices']):,}",
             float(ff[-1]["min_angle"]), float(ff[-1]["mean_quality"]), whole,
             f"{ff_made / whole:,.0f}"))
    no_transfer = step * (1.0 - transfer_share)
    print("| | | vtkAdaptiveRemesher without the transfer (*) | | | | | %.2f | %s | %.2f |"
          % (no_transfer, f"{made / no_transfer:,.0f}", (made / no_transfer) / (ff_made / adapt)))
    print("| | | FreeFEM adaptmesh alone | | | | | %.2f | %s | |"
          % (adapt, f"{ff_made / adapt:,.0f}"))
    notes.append("%s: our step's wall time %.2f s (transfer %.0f%% of it); FreeFEM's "
                 "interpolation %.3f s; adaptmesh err=%s" % (f"{n:,}", wall, 100 * transfer_share,
                                                          interp, ff[-1]["err"]))
print()
print("(*) our CPU seconds less the transfer's share of the step's wall time.")
for note in notes:
    print(note)
EOF
