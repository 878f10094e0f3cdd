"""pvpython test: the filters' defaults on readers that were never updated.

A pvpython reader knows no arrays until it runs, so ParaView's array-list
domains cannot pick a default there; the XML keeps its own (MeshSize,
RemeshPatch) instead. Every filter below is created on such a fresh pipeline,
without UpdatePipeline before its creation.

usage: pvpython --force-offscreen-rendering TestDefaults.py <plugin> <Data dir>
"""
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())


def fetch(proxy):
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


def edge_lengths(mesh):
    lengths = []
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        p = [mesh.GetPoint(ids.GetId(k)) for k in range(3)]
        for k in range(3):
            a, b = p[k], p[(k + 1) % 3]
            lengths.append(math.hypot(a[0] - b[0], a[1] - b[1]))
    return lengths


def equilateral_count(area, h):
    """Triangles of side h that fill the area: the uniform mesh's count, within a few %."""
    return area / (math.sqrt(3.0) / 4.0 * h * h)


# Advancing Front Mesher on contraction.vtp: an L-shaped channel of area 50,
# 20 by 4, whose MeshSize runs from 0.05 to 0.6 (see the file).
contraction = os.path.join(data, "contraction.vtp")
graded = fetch(AdvancingFrontMesher(Input=XMLPolyDataReader(FileName=[contraction])))
uniform = fetch(AdvancingFrontMesher(Input=XMLPolyDataReader(FileName=[contraction]),
                                     SizeArray=["POINTS", "None"], TargetSize=0.05))
expected_uniform = equilateral_count(50.0, 0.05)
# Without sizes, the default Target Size (0) is a twentieth of the larger
# side: 20 / 20 = 1, whatever the unit; the same domain 1e5 times larger
# (metres for centimetres) gets the same triangles.
automatic = AdvancingFrontMesher(Input=XMLPolyDataReader(FileName=[contraction]),
                                 SizeArray=["POINTS", "None"])
assert automatic.TargetSize == 0.0, automatic.TargetSize
n_automatic = fetch(automatic).GetNumberOfCells()
expected_automatic = equilateral_count(50.0, 1.0)
assert abs(n_automatic - expected_automatic) < 0.25 * expected_automatic, (n_automatic, expected_automatic)
scaled = Transform(Input=XMLPolyDataReader(FileName=[contraction]))
scaled.Transform.Scale = [1e5, 1e5, 1.0]
n_scaled = fetch(AdvancingFrontMesher(Input=scaled, SizeArray=["POINTS", "None"])).GetNumberOfCells()
assert n_scaled == n_automatic, (n_scaled, n_automatic)
n_graded, n_uniform = graded.GetNumberOfCells(), uniform.GetNumberOfCells()
assert abs(n_uniform - expected_uniform) < 0.1 * expected_uniform, (n_uniform, expected_uniform)
assert 0 < n_graded < n_uniform / 10, "default ignored MeshSize: %d vs uniform %d" % (n_graded, n_uniform)
# Only the file's sizes allow edges this long; the uniform mesh keeps near 0.05.
assert max(edge_lengths(graded)) > 0.3, max(edge_lengths(graded))
assert max(edge_lengths(uniform)) < 0.1, max(edge_lengths(uniform))

# The same default once the reader has run (the GUI's case) and named explicitly.
updated = XMLPolyDataReader(FileName=[contraction])
updated.UpdatePipeline()
for kwargs in ({}, {"SizeArray": ["POINTS", "MeshSize"]}):
    again = fetch(AdvancingFrontMesher(Input=updated, **kwargs))
    assert again.GetNumberOfCells() == n_graded, (kwargs, again.GetNumberOfCells(), n_graded)
mesher = AdvancingFrontMesher(Input=updated)
assert list(mesher.SizeArray) == ["POINTS", "MeshSize"], list(mesher.SizeArray)
# An emptied choice means the default again; a name the input lacks is an error.
reset = AdvancingFrontMesher(Input=updated, SizeArray=[])
assert fetch(reset).GetNumberOfCells() == n_graded
assert fetch(AdvancingFrontMesher(Input=updated, SizeArray=["POINTS", "NoSuchArray"])).GetNumberOfCells() == 0
# Sizes belong to points with one value each: a cell array or a vector is an
# error, while the same constant as a point array meshes.
as_cells = Calculator(Input=updated, AttributeType="Cell Data", ResultArrayName="h", Function="0.5")
assert fetch(AdvancingFrontMesher(Input=as_cells, SizeArray=["CELLS", "h"])).GetNumberOfCells() == 0
as_vector = Calculator(Input=updated, ResultArrayName="v", Function="0.5*iHat + 0.5*jHat")
assert fetch(AdvancingFrontMesher(Input=as_vector, SizeArray=["POINTS", "v"])).GetNumberOfCells() == 0
as_points = Calculator(Input=updated, ResultArrayName="h", Function="0.5")
coarse = fetch(AdvancingFrontMesher(Input=as_points, SizeArray=["POINTS", "h"]))
expected_coarse = equilateral_count(50.0, 0.5)
assert abs(coarse.GetNumberOfCells() - expected_coarse) < 0.2 * expected_coarse, coarse.GetNumberOfCells()

# Triangle Poly Reader on square_hole.poly: the outer square's vertices have
# size 0.05, the hole's (side 0.2, at 0.4..0.6) 0.02, so its boundary carries
# 0.8 / 0.02 = 40 points where 0.05 would give 16.
def hole_points(mesh):
    count = 0
    for i in range(mesh.GetNumberOfPoints()):
        x, y, _ = mesh.GetPoint(i)
        inside = 0.4 - 1e-9 <= x <= 0.6 + 1e-9 and 0.4 - 1e-9 <= y <= 0.6 + 1e-9
        on_side = min(abs(x - 0.4), abs(x - 0.6), abs(y - 0.4), abs(y - 0.6)) < 1e-9
        count += inside and on_side
    return count


poly = os.path.join(data, "square_hole.poly")
poly_graded = fetch(AdvancingFrontMesher(Input=TrianglePolyReader(FileName=poly)))
poly_uniform = fetch(AdvancingFrontMesher(Input=TrianglePolyReader(FileName=poly),
                                          SizeArray=["POINTS", "None"]))
assert hole_points(poly_graded) >= 36, hole_points(poly_graded)
assert hole_points(poly_uniform) <= 20, hole_points(poly_uniform)
assert poly_graded.GetNumberOfCells() > poly_uniform.GetNumberOfCells()
expected_poly = equilateral_count(0.96, 0.05)
assert abs(poly_uniform.GetNumberOfCells() - expected_poly) < 0.1 * expected_poly

# Patch Remesher on a fresh pipeline: RemeshPatch flags every cell and MeshSize
# is halved, so the interior gets about four times the triangles (the kept
# boundary keeps its points, hence the margin).
base = AdvancingFrontMesher(Input=TrianglePolyReader(FileName=poly))
flagged = Calculator(Input=base, AttributeType="Cell Data", ResultArrayName="RemeshPatch",
                     Function="1")
halved = Calculator(Input=flagged, ResultArrayName="MeshSize", Function="0.5*MeshSize")
patched = PatchRemesher(Input=halved)
assert patched.PatchArray == "RemeshPatch" and patched.SizeArray == "MeshSize"
n_patched = fetch(patched).GetNumberOfCells()
n_base = poly_graded.GetNumberOfCells()
assert n_patched > 2.5 * n_base, (n_patched, n_base)
assert max(edge_lengths(servermanager.Fetch(patched))) < 0.04

# Once its input has run and carries other cell arrays (Quality, MinAngle) but
# no RemeshPatch, the default stays RemeshPatch and the filter reports the
# missing array instead of remeshing by whichever cell array comes first.
base.UpdatePipeline()
unflagged = PatchRemesher(Input=base)
assert unflagged.PatchArray == "RemeshPatch", unflagged.PatchArray
assert fetch(unflagged).GetNumberOfCells() == 0

# Segment Tree Probe on fresh pipelines: the default mask name and the data.
source = Calculator(Input=AdvancingFrontMesher(Input=TrianglePolyReader(FileName=poly)),
                    ResultArrayName="f", Function="coordsX + 2*coordsY")
target = AdvancingFrontMesher(Input=XMLPolyDataReader(FileName=[os.path.join(data, "square.vtp")]),
                              SizeArray=["POINTS", "None"], TargetSize=0.1)
probed = fetch(SegmentTreeProbe(Input=target, Source=source))
mask = probed.GetPointData().GetArray("vtkValidPointMask")
f = probed.GetPointData().GetArray("f")
assert mask is not None and f is not None
for i in range(probed.GetNumberOfPoints()):
    x, y, _ = probed.GetPoint(i)
    in_hole = 0.4 + 1e-9 < x < 0.6 - 1e-9 and 0.4 + 1e-9 < y < 0.6 - 1e-9
    if mask.GetTuple1(i) == 1:
        assert abs(f.GetTuple1(i) - (x + 2 * y)) < 1e-9, i
    else:
        assert in_hole and math.isnan(f.GetTuple1(i)), (i, x, y)

# Adaptive Remesh and Mesh Size From Solution without a Solution Array (a
# fresh pipeline lists no arrays, so pvpython leaves the choice empty): the
# solution is the first point array that is not the mesher's own, u here,
# and the result is the one u named explicitly gives.
solved = Calculator(Input=AdvancingFrontMesher(Input=XMLPolyDataReader(FileName=[contraction])),
                    ResultArrayName="u", Function="tanh(4*(coordsX-8))")
implicit = AdaptiveRemesh(Input=solved, TargetNumberOfPoints=2000)
explicit = AdaptiveRemesh(Input=solved, TargetNumberOfPoints=2000, SolutionArray=["POINTS", "u"])
n_implicit = fetch(implicit).GetNumberOfPoints()
assert n_implicit > 1000, n_implicit
n_explicit = fetch(explicit).GetNumberOfPoints()
assert n_implicit == n_explicit, (n_implicit, n_explicit)
sizes = fetch(MeshSizeFromSolution(Input=solved)).GetPointData().GetArray("MeshSize")
assert sizes is not None and sizes.GetNumberOfTuples() > 0

print("defaults test passed: contraction %d graded vs %d uniform, square_hole %d vs %d, "
      "patch %d from %d" % (n_graded, n_uniform, poly_graded.GetNumberOfCells(),
                            poly_uniform.GetNumberOfCells(), n_patched, n_base))
