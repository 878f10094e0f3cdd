"""pvpython test: the Gmsh reader and writer in ParaView, checked against meshio.

- OpenDataFile("x.msh") picks the Gmsh reader, SaveData("y.msh") the Gmsh writer;
- meshio reads what the writer writes, in versions 4.1 and 2.2: the same points
  (bit for bit), triangles, boundary lines, physical tags and point data;
- the reader reads what meshio writes (gmsh22 and gmsh, i.e. 4.1): points,
  triangles, physical tags of triangles and lines (as Reference and
  BoundaryMarker) and point data;
- Data/square.msh (written by the Gmsh SDK) opens with its tags and "u".

usage: pvpython --force-offscreen-rendering TestGmshMeshio.py <plugin> <work dir>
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
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")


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


def triangles(mesh):
    out = []
    for c in range(mesh.GetNumberOfCells()):
        assert mesh.GetCellType(c) == 5
        ids = mesh.GetCell(c).GetPointIds()
        out.append([ids.GetId(k) for k in range(3)])
    return np.array(out, dtype=int)


# Data/square.msh: the unit square meshed by the Gmsh SDK, sides 1-4 (y = 0,
# x = 1, y = 1, x = 0), surface 7, $NodeData u = x + 2y.
reader = OpenDataFile(os.path.join(DATA, "square.msh"))
assert reader is not None, "OpenDataFile found no reader for .msh"
assert reader.GetXMLName() == "GmshReader", reader.GetXMLName()
grid = servermanager.Fetch(reader)
assert grid.GetNumberOfCells() > 20, grid.GetNumberOfCells()
assert set(cell_array(grid, "Reference")) == {7}
xyz = points(grid)
assert np.allclose(point_array(grid, "u")[:, 0], xyz[:, 0] + 2 * xyz[:, 1], atol=1e-14)
assert set(point_array(grid, "BoundaryMarker")[:, 0]) == {-1, 1, 2, 3, 4}

# A mesh of our own with two regions, a scalar and a vector on the points.
rng = np.random.default_rng(29)
xy = [(0, 0), (0.5, 0), (1, 0), (1, 0.5), (1, 1), (0.5, 1), (0, 1), (0, 0.5), (0.5, 0.5)]
pts = np.array(xy, dtype=float) + np.r_[rng.uniform(-1e-3, 1e-3, (8, 2)) / 3, [[0, 0]]]
ring = list(range(8))
tri = np.array([[i, (i + 1) % 8, 8] for i in ring])
lines = np.array([[i, (i + 1) % 8] for i in ring])
u = rng.uniform(-1, 1, 9)
v = rng.uniform(-1, 1, (9, 3))
# meshio's 4.1 writer takes the entities from the nodes' (dim, tag) and gives
# each entity one physical tag: the sides' nodes are on the curves 1-4 and
# the centre on the surface 1, so in 4.1 both halves are region 10 (2.2 has
# a physical tag per element: 10 and 11).
dim_tags = np.array([[1, 1 + i // 2] for i in ring] + [[2, 1]])
for fmt in ("gmsh22", "gmsh"):
    regions = [10] * 4 + ([11] * 4 if fmt == "gmsh22" else [10] * 4)
    # The reader reads what meshio writes: tags of triangles and lines, point data.
    # One block of lines per side: meshio's 4.1 writer puts a block in one entity.
    theirs = meshio.Mesh(np.c_[pts, np.zeros(9)],
                         [("line", lines[2 * k:2 * k + 2]) for k in range(4)] + [("triangle", tri)],
                         point_data={"u": u, "v": v, "gmsh:dim_tags": dim_tags},
                         cell_data={"gmsh:physical": [[k + 1] * 2 for k in range(4)] + [regions],
                                    "gmsh:geometrical": [[k + 1] * 2 for k in range(4)]
                                    + [[1 + (r == 11) for r in regions]]})
    name = path("from_meshio_%s.msh" % fmt)
    meshio.write(name, theirs, file_format=fmt, binary=False)
    g = servermanager.Fetch(OpenDataFile(name))
    assert np.array_equal(points(g)[:, :2], pts), "%s: coordinates differ from meshio's" % fmt
    assert np.array_equal(triangles(g), tri), fmt
    assert list(cell_array(g, "Reference")) == regions, fmt
    assert list(point_array(g, "BoundaryMarker")[:, 0]) == [1, 1, 2, 2, 3, 3, 4, 4, -1], fmt
    assert np.array_equal(point_array(g, "u")[:, 0], u), "%s: u differs" % fmt
    assert np.array_equal(point_array(g, "v"), v), "%s: v differs" % fmt

    # meshio reads what the writer writes, SaveData picking it by the extension.
    version = 22 if fmt == "gmsh22" else 41
    source = OpenDataFile(name)
    ours = path("written_%d.msh" % version)
    SaveData(ours, proxy=source, FileVersion=version)
    m = meshio.read(ours)
    assert np.array_equal(m.points[:, :2], pts), "%s: meshio reads other coordinates" % fmt
    # meshio gives a block per entity (one per physical tag in our files).
    blocks = {}
    for k, b in enumerate(m.cells):
        data, tags = blocks.get(b.type, (np.zeros((0, b.data.shape[1]), int), np.zeros(0, int)))
        blocks[b.type] = (np.r_[data, b.data], np.r_[tags, m.cell_data["gmsh:physical"][k]])
    assert set(blocks) == {"line", "triangle"}, set(blocks)
    assert np.array_equal(blocks["triangle"][0], tri), fmt
    assert list(blocks["triangle"][1]) == regions, fmt
    edges = {tuple(e): r for e, r in zip(blocks["line"][0].tolist(), blocks["line"][1])}
    assert edges == {(i, (i + 1) % 8): 1 + i // 2 for i in ring}, edges
    assert np.array_equal(m.point_data["u"], u), "%s: meshio reads another u" % fmt
    assert np.array_equal(m.point_data["v"], v), "%s: meshio reads another v" % fmt
    with open(ours) as f:
        head = f.read(40)
    assert head.startswith("$MeshFormat\n%s " % ("2.2" if version == 22 else "4.1")), head

writer = CreateWriter(path("probe.msh"), reader)
assert writer.GetXMLName() == "GmshWriter", writer.GetXMLName()
Delete(writer)
print("pvpython Gmsh test passed: meshio and the module read each other's 2.2 and 4.1 files")
