"""pvpython test: load the plugin, read a .poly file with its reader, mesh it.

usage: pvpython --force-offscreen-rendering TestMeshPolyFile.py <plugin> <Data dir>
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

reader = TrianglePolyReader(FileName=os.path.join(data, "square_hole.poly"))
mesher = AdvancingFrontMesher(Input=reader, TargetSize=0.05)
mesher.UpdatePipeline()
mesh = servermanager.Fetch(mesher)

cells = mesh.GetNumberOfCells()
assert cells > 100, "too few triangles: %d" % cells
area = 0.0
for c in range(cells):
    ids = mesh.GetCell(c).GetPointIds()
    p = [mesh.GetPoint(ids.GetId(k)) for k in range(3)]
    area += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]))
assert abs(area - 0.96) < 1e-12, "area %r, expected 0.96" % area
for name in ("Quality", "MinAngle"):
    assert mesh.GetCellData().GetArray(name) is not None, name
for name in ("MeshSize", "BoundaryMarker"):
    assert mesh.GetPointData().GetArray(name) is not None, name

# The .vtp route with the size array chosen by name, as in the GUI.
boundary = XMLPolyDataReader(FileName=[os.path.join(data, "contraction.vtp")])
graded = AdvancingFrontMesher(Input=boundary, SizeArray=["POINTS", "MeshSize"], TargetSize=0.5)
graded.UpdatePipeline()
g = servermanager.Fetch(graded)
assert g.GetNumberOfCells() > 500, g.GetNumberOfCells()
print("pvpython plugin test passed: %d and %d triangles" % (cells, g.GetNumberOfCells()))
