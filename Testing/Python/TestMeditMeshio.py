"""pvpython test: the Medit reader and writer in ParaView, checked against meshio.

- OpenDataFile("x.mesh") picks the Medit reader, SaveData("y.mesh") the Medit writer;
- meshio reads what the writer writes: the same points (bit for bit), triangles,
  edges and references, in .mesh and in binary .meshb;
- the reader reads what meshio writes (.mesh, and .meshb of version 4),
  references and edges included, and the
  module's Adaptive Remesh runs on it with the .sol's solution;
- meshio's medit format keeps only the references of points and cells (the
  first integer array of each), no other point data and no .sol: a field it is
  handed is dropped with a warning, which the test records.

usage: pvpython --force-offscreen-rendering TestMeditMeshio.py <plugin> <work dir>
"""
import os
import sys

import numpy as np

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

plugin, work = sys.argv[1], sys.argv[2]
try:
    import meshio
except ImportError:
    print("meshio is not installed (Debian: python3-meshio): skipped")
    sys.exit(77)
LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(work, exist_ok=True)


def path(name):
    return os.path.join(work, name)


def point_array(mesh, name):
    a = mesh.GetPointData().GetArray(name)
    assert a is not None, "no point array %s" % name
    return np.array([a.GetTuple(i) for i in range(a.GetNumberOfTuples())])


def cell_array(mesh, name):
    a = mesh.GetCellData().GetArray(name)
    assert a is not None, "no cell array %s" % name
    return np.array([a.GetTuple1(i) for i in range(a.GetNumberOfTuples())])


def points(mesh):
    return np.array([mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())])


def cells(mesh, vtk_type):
    out = []
    for c in range(mesh.GetNumberOfCells()):
        if mesh.GetCellType(c) == vtk_type:
            ids = mesh.GetCell(c).GetPointIds()
            out.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return np.array(out, dtype=int).reshape(-1, 3 if vtk_type == 5 else 2)


# A FreeFEM-style file: a square of eight triangles around a centre vertex,
# sides tagged 1-4, regions 1 and 2, a corner, and a .sol with a scalar
# (x + 2y) and a metric.
xy = [(0, 0), (0.5, 0), (1, 0), (1, 0.5), (1, 1), (0.5, 1), (0, 1), (0, 0.5), (0.5, 0.5)]
tags = [4, 1, 1, 2, 2, 3, 3, 4, 0]
ring = list(range(8))
with open(path("square.mesh"), "w") as f:
    f.write("MeshVersionFormatted 1\n\nDimension\n2\n\nVertices\n9\n")
    f.writelines("%r %r %d\n" % (x, y, t) for (x, y), t in zip(xy, tags))
    f.write("\nEdges\n8\n")
    f.writelines("%d %d %d\n" % (i + 1, (i + 1) % 8 + 1, 1 + i // 2) for i in ring)
    f.write("\nTriangles\n8\n")
    f.writelines("%d %d 9 %d\n" % (i + 1, (i + 1) % 8 + 1, 1 + (i >= 4)) for i in ring)
    f.write("\nCorners\n1\n1\n\nEnd\n")
with open(path("square.sol"), "w") as f:
    f.write("MeshVersionFormatted 1\n\nDimension 2\n\nSolAtVertices\n9\n2 1 3\n\n")
    f.writelines("%r %r 0 %r\n" % (x + 2 * y, 1 + x, 1 + y) for x, y in xy)
    f.write("\nEnd\n")

reader = OpenDataFile(path("square.mesh"))
assert reader is not None, "OpenDataFile found no reader for .mesh"
assert reader.GetXMLName() == "MeditReader", reader.GetXMLName()
grid = servermanager.Fetch(reader)
assert grid.GetNumberOfCells() == 8, grid.GetNumberOfCells()
assert list(point_array(grid, "BoundaryMarker")[:, 0]) == [1, 1, 2, 2, 3, 3, 4, 4, -1]
assert np.allclose(point_array(grid, "Solution")[:, 0], [x + 2 * y for x, y in xy])
assert point_array(grid, "Metric").shape == (9, 3)

# SaveData picks the Medit writer by the extension; meshio reads its output.
SaveData(path("written.mesh"), proxy=reader)
writer = CreateWriter(path("probe.mesh"), reader)
assert writer.GetXMLName() == "MeditWriter", writer.GetXMLName()
Delete(writer)
assert os.path.exists(path("written.sol")), "no .sol beside the written .mesh"
m = meshio.read(path("written.mesh"))
assert m.points.shape == (9, 2), m.points.shape
assert np.array_equal(m.points, points(grid)[:, :2]), "meshio reads other coordinates"
assert list(m.point_data["medit:ref"]) == tags, m.point_data["medit:ref"]
blocks = {b.type: (b.data, m.cell_data["medit:ref"][k]) for k, b in enumerate(m.cells)}
assert set(blocks) == {"line", "triangle"}, set(blocks)
assert np.array_equal(blocks["triangle"][0], cells(grid, 5))
assert list(blocks["triangle"][1]) == [1, 1, 1, 1, 2, 2, 2, 2]
# The boundary edges, each from the vertex its tag is kept on.
edges = {tuple(e): r for e, r in zip(blocks["line"][0].tolist(), blocks["line"][1])}
assert edges == {(i, (i + 1) % 8): 1 + i // 2 for i in ring}, edges

# The binary .meshb both ways: meshio reads ours (version 2) and we read
# meshio's (version 4, 64-bit integers), points bit for bit.
SaveData(path("written.meshb"), proxy=reader)
assert os.path.exists(path("written.solb")), "no .solb beside the written .meshb"
mb = meshio.read(path("written.meshb"))
assert np.array_equal(mb.points, points(grid)[:, :2]) and list(mb.point_data["medit:ref"]) == tags
meshio.write(path("from_meshio.meshb"), m)
gb = servermanager.Fetch(OpenDataFile(path("from_meshio.meshb")))
assert np.array_equal(points(gb), points(grid)), "coordinates of meshio's .meshb differ"
assert list(point_array(gb, "BoundaryMarker")[:, 0]) == [1, 1, 2, 2, 3, 3, 4, 4, -1]
assert list(cell_array(gb, "Reference")) == [1, 1, 1, 1, 2, 2, 2, 2]
gs = servermanager.Fetch(OpenDataFile(path("written.meshb")))
assert np.allclose(point_array(gs, "Solution")[:, 0], [x + 2 * y for x, y in xy]), "the .solb"

# meshio writes a mesh with references and a float point field; the reader
# reads its points, tags and edges; the float field is what meshio drops.
rng = np.random.default_rng(3)
pts = np.array(xy, dtype=float) + np.r_[rng.uniform(-1e-3, 1e-3, (8, 2)) / 3, [[0, 0]]]
tri = np.array([[i, (i + 1) % 8, 8] for i in ring])
lines = np.array([[i, (i + 1) % 8] for i in ring])
out = meshio.Mesh(pts, [("line", lines), ("triangle", tri)],
                  point_data={"medit:ref": np.array(tags), "u": pts[:, 0]},
                  cell_data={"medit:ref": [np.arange(8) + 10, np.arange(8) + 20]})
meshio.write(path("from_meshio.mesh"), out)  # prints that it skips u
theirs = OpenDataFile(path("from_meshio.mesh"))
g = servermanager.Fetch(theirs)
assert g.GetPointData().GetArray("u") is None, "meshio's medit writer keeps only the references"
assert np.array_equal(points(g)[:, :2], pts), "coordinates differ from meshio's"
assert list(point_array(g, "Reference")[:, 0]) == tags
assert list(cell_array(g, "Reference")) == list(range(20, 28))
assert list(point_array(g, "BoundaryMarker")[:, 0]) == list(range(10, 18)) + [-1]
theirs.EdgesAsLines = 1
g = servermanager.Fetch(theirs)
assert g.GetNumberOfCells() == 16
assert list(cell_array(g, "Reference")) == list(range(20, 28)) + list(range(10, 18))

# The module's adaptive step runs on the reader's output, the .sol's
# scalar being the solution it adapts to.
adapted = AdaptiveRemesh(Input=reader, TargetNumberOfPoints=60)
new = servermanager.Fetch(adapted)
assert new.GetNumberOfPoints() > 30, new.GetNumberOfPoints()
SaveData(path("adapted.mesh"), proxy=adapted)
a = meshio.read(path("adapted.mesh"))
assert len(a.points) == new.GetNumberOfPoints()
line_refs = [a.cell_data["medit:ref"][k] for k, b in enumerate(a.cells) if b.type == "line"]
assert len(line_refs) == 1 and set(np.unique(line_refs[0])) == {1, 2, 3, 4}, line_refs
print("pvpython Medit test passed: meshio reads our %d-point adapted mesh with its 4 side tags"
      % len(a.points))
