"""pvpython test: FreeFEM solves on a .mesh the Medit writer wrote, and the
Medit reader reads FreeFEM's savemesh and savesol output back.

The mesh is the unit square in triangles, its sides tagged 1 (y = 0), 2, 3, 4
(x = 0) through BoundaryMarker, its halves 5 (x < 1/2) and 6 as cell
references. FreeFEM (Poisson.edp beside this script) solves the Laplace
equation with u = x + 2y on sides 1-3 and du/dn = -1 on side 4, which P1
elements solve exactly only if every tag came through; it reports the error,
the region's area and each side's length, and saves the mesh, u and a metric
(savesol type 3: xx, xy, yy). The reader must find u = x + 2y (to savesol's six
digits) and the metric's components, and the same tags.

Exits 77 (skipped) without FreeFem++ or its medit plugin (Debian: freefem++
and libfreefem++).

usage: pvpython --force-offscreen-rendering TestMeditFreeFem.py <plugin> <work dir>
"""
import builtins
import glob
import os
import shutil
import subprocess
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

# The names paraview.simple brings in include numpy's max, abs and sum, so
# the test calls Python's through builtins.

plugin, work = sys.argv[1], sys.argv[2]
freefem = shutil.which("FreeFem++") or shutil.which("freefem++")
if not freefem:
    print("FreeFem++ is not installed: skipped")
    sys.exit(77)
# savesol lives in FreeFEM's medit plugin. Debian 12's FreeFem++ 4.11 looks
# for plugins in /usr/lib/ff++/4.9/lib while libfreefem++ installs them in
# /usr/lib/freefem++, so the folder that holds it goes on FF_LOADPATH.
plugins = glob.glob("/usr/lib/freefem++/medit.so") + glob.glob("/usr/lib/ff++/*/lib/medit.so") \
    + glob.glob("/usr/local/lib/ff++/*/lib/medit.so")
if not plugins:
    print("FreeFEM's medit plugin (savesol; Debian: libfreefem++) is missing: skipped")
    sys.exit(77)
LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(work, exist_ok=True)
N = 8

square = ProgrammableSource(OutputDataSetType="vtkUnstructuredGrid", Script="""
from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints
N = %d
pts = vtkPoints()
pts.SetDataTypeToDouble()
marker = vtkIntArray()
marker.SetName("BoundaryMarker")
for j in range(N + 1):
    for i in range(N + 1):
        pts.InsertNextPoint(i / N, j / N, 0.0)
        # The tag of the side the vertex starts going counter-clockwise.
        m = -1
        if j == 0 and i < N: m = 1
        elif i == N and j < N: m = 2
        elif j == N and i > 0: m = 3
        elif i == 0 and j > 0: m = 4
        marker.InsertNextValue(m)
output.SetPoints(pts)
output.GetPointData().AddArray(marker)
region = vtkIntArray()
region.SetName("Reference")
output.Allocate(2 * N * N)
for j in range(N):
    for i in range(N):
        a = j * (N + 1) + i
        for t in ((a, a + 1, a + N + 2), (a, a + N + 2, a + N + 1)):
            output.InsertNextCell(5, 3, t)
            region.InsertNextValue(5 if i < N / 2 else 6)
output.GetCellData().AddArray(region)
""" % N)
ours = os.path.join(work, "ours.mesh")
SaveData(ours, proxy=square)

edp = os.path.join(os.path.dirname(os.path.abspath(__file__)), "Poisson.edp")
env = dict(os.environ)
env["FF_LOADPATH"] = os.path.dirname(plugins[0]) + (":" + env["FF_LOADPATH"] if "FF_LOADPATH" in env else "")
run = subprocess.run([freefem, "-nw", "-v", "0", edp], cwd=work, env=env,
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                     timeout=120)
print(run.stdout[-3000:])
assert run.returncode == 0, "FreeFem++ failed"
report = {}
for line in run.stdout.splitlines():
    words = line.split()
    if len(words) >= 2 and words[0].startswith("arm."):
        report[words[0][4:]] = [float(w) for w in words[1:]]
# FreeFEM counts the edges between the two regions as boundary edges too.
assert report["counts"] == [(N + 1) ** 2, 2 * N * N, 4 * N + N], report["counts"]
assert report["maxerr"][0] < 1e-9, "FreeFEM's solution is off by %g: a tag was lost" % report["maxerr"][0]
assert builtins.abs(report["area5"][0] - 0.5) < 1e-12, report["area5"]
for side in range(1, 5):
    assert builtins.abs(report["side%d" % side][0] - 1.0) < 1e-12, (side, report["side%d" % side])

# FreeFEM's savemesh and savesol, read back (the .sol beside is found).
theirs = OpenDataFile(os.path.join(work, "ff.mesh"))
assert theirs.GetXMLName() == "MeditReader", theirs.GetXMLName()
g = servermanager.Fetch(theirs)
assert g.GetNumberOfPoints() == (N + 1) ** 2 and g.GetNumberOfCells() == 2 * N * N
u = g.GetPointData().GetArray("Solution")
metric = g.GetPointData().GetArray("Metric")
assert u is not None and metric is not None, "savesol's fields are missing"
assert metric.GetNumberOfComponents() == 3
marker = g.GetPointData().GetArray("BoundaryMarker")
refs = g.GetCellData().GetArray("Reference")
worst = 0.0
for i in range(g.GetNumberOfPoints()):
    x, y, _ = g.GetPoint(i)
    # savesol writes six significant digits.
    worst = builtins.max(worst, builtins.abs(u.GetTuple1(i) - (x + 2 * y)) / (1.0 + x + 2 * y))
    m = metric.GetTuple3(i)
    assert builtins.abs(m[0] - (1 + x)) < 1e-5 * (1 + x) and builtins.abs(m[1] - 0.5 * y) < 1e-5 \
        and m[2] == 2.0, (i, m)
    on = [y == 0 and x < 1, x == 1 and y < 1, y == 1 and x > 0, x == 0 and y > 0]
    expected = on.index(True) + 1 if any(on) else -1
    assert marker.GetTuple1(i) == expected, (i, x, y, marker.GetTuple1(i), expected)
assert worst < 1e-5, "the solution read back is off by %g" % worst
for c in range(g.GetNumberOfCells()):
    ids = g.GetCell(c).GetPointIds()
    cx = builtins.sum(g.GetPoint(ids.GetId(k))[0] for k in range(3)) / 3
    assert refs.GetTuple1(c) == (5 if cx < 0.5 else 6), (c, cx, refs.GetTuple1(c))
print("pvpython FreeFEM test passed: FreeFEM solved on our mesh to %g, and we read its "
      "savemesh and savesol (u = x + 2y to %g)" % (report["maxerr"][0], worst))
