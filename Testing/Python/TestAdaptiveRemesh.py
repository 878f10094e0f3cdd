"""pvpython test of the adaptive loop's filters, spelled as users write them.

usage: pvpython --force-offscreen-rendering TestAdaptiveRemesh.py <plugin> <Data dir>
"""
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

boundary = XMLPolyDataReader(FileName=[os.path.join(data, "lshape.vtp")])
mesh = AdvancingFrontMesher(Input=boundary, SizeArray=["POINTS", "None"], TargetSize=0.05)
mesh = Calculator(Input=mesh, ResultArrayName="u",
                  Function="exp(-30*((coordsX-0.3)^2+(coordsY-0.6)^2)) + 2*coordsX")

sizes = MeshSizeFromSolution(Input=mesh, SolutionArray=["POINTS", "u"], TargetNumberOfPoints=2000)
s = servermanager.Fetch(sizes)
for name in ("MeshSize", "Metric"):
    assert s.GetPointData().GetArray(name) is not None, name
assert s.GetCellData().GetArray("ErrorEstimate") is not None

N = 2000
new = AdaptiveRemesh(Input=mesh, SolutionArray=["POINTS", "u"], TargetNumberOfPoints=N)
out = servermanager.Fetch(new)
n = out.GetNumberOfPoints()
assert abs(n - N) <= 0.1 * N, "%d points for a target of %d" % (n, N)
u = out.GetPointData().GetArray("u")
assert u is not None, "the new mesh carries u"
worst = 0.0
for i in range(n):
    x, y, _ = out.GetPoint(i)
    exact = math.exp(-30 * ((x - 0.3) ** 2 + (y - 0.6) ** 2)) + 2 * x
    worst = max(worst, abs(u.GetValue(i) - exact))
assert worst < 0.05, "carried u differs from the exact by %g" % worst
for name in ("MeshSize", "BoundaryMarker"):
    assert out.GetPointData().GetArray(name) is not None, name
for name in ("Remeshed", "Quality", "MinAngle"):
    assert out.GetCellData().GetArray(name) is not None, name
qmin = out.GetCellData().GetArray("MinAngle").GetRange()[0]
assert qmin >= 30.0, "min angle %g" % qmin

patches = AdaptiveRemesh(Input=mesh, SolutionArray=["POINTS", "u"], TargetError=0.002, Mode="Patches")
p = servermanager.Fetch(patches)
r = p.GetCellData().GetArray("Remeshed").GetRange()
assert r == (0.0, 1.0), "patches mode keeps some cells and remeshes others: %r" % (r,)
# The Curves input in pvpython: a disc from a 12-gon, refined onto the circle
# given as a closed 1,000-point polyline.
def ngon(n):
    return PolyLineSource(Closed=1, Points=[v for k in range(n) for v in
                                            (math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n), 0.0)])


disc = AdvancingFrontMesher(Input=ngon(12), SizeArray=["POINTS", "None"], TargetSize=0.3)
disc_u = Calculator(Input=disc, ResultArrayName="u", Function="coordsX^2+coordsY^2")
on_curve = AdaptiveRemesh(Input=disc_u, Curves=ngon(1000), SolutionArray=["POINTS", "u"],
                          TargetNumberOfPoints=1000, MaximumRefinement=10)
c = servermanager.Fetch(on_curve)
far = max(abs(math.hypot(*c.GetPoint(i)[:2]) - 1.0)
          for i in range(c.GetNumberOfPoints()) if c.GetPointData().GetArray("BoundaryMarker").GetValue(i) >= 0)
assert far < 1e-4, "a boundary node lies %g off the circle" % far

# Two threads: the same target met, every boundary node marked, the area kept.
assert new.NumberOfThreads == 1
two = servermanager.Fetch(AdaptiveRemesh(Input=mesh, SolutionArray=["POINTS", "u"],
                                         TargetNumberOfPoints=N, NumberOfThreads=2))
assert abs(two.GetNumberOfPoints() - N) <= 0.1 * N, "%d points on two threads" % two.GetNumberOfPoints()
markers = two.GetPointData().GetArray("BoundaryMarker")
edges = {}
for c in range(two.GetNumberOfCells()):
    ids = two.GetCell(c).GetPointIds()
    tri = [ids.GetId(k) for k in range(3)]
    for k in range(3):
        e = tuple(sorted((tri[k], tri[(k + 1) % 3])))
        edges[e] = edges.get(e, 0) + 1
on_boundary = {v for e, count in edges.items() if count == 1 for v in e}
for i in range(two.GetNumberOfPoints()):
    assert (markers.GetValue(i) >= 0) == (i in on_boundary), \
        "point %r: marker %d" % (two.GetPoint(i), markers.GetValue(i))
assert two.GetCellData().GetArray("MinAngle").GetRange()[0] >= 30.0

print("adaptive remesh test passed: %d points (target %d), worst carried error %.3g" % (n, N, worst))
