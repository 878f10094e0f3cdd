"""One whole-domain adaptive step in pvpython: a solution on an old mesh, a
size field from it, a new mesh graded by that field, the solution probed onto
the new mesh.

The "solution" is the corner singularity of the L-shape, u = r^(2/3)
sin(2 theta / 3) around the re-entrant corner (0.4, 0.4), theta measured from
the edge x = 0.4 (upward) through the domain's 270 degrees, so u = 0 on both
edges at the corner (what a Laplace solve gives there); a finite element code
would supply it instead. The size
field asks for edges that keep the linear interpolation error of u about
equal everywhere: h = C / |grad u|, clamped to [H_MIN, H_MAX].

Then the same step for one patch only: the old cells near the corner are
remeshed with Patch Remesher and every other old cell is kept.

usage: pvpython --force-offscreen-rendering adaptive_loop.py <plugin> <Data dir> [output.vtu]
"""
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

plugin, data = sys.argv[1], sys.argv[2]
output = sys.argv[3] if len(sys.argv) > 3 else None
LoadPlugin(plugin, remote=False, ns=globals())

H_MAX, H_MIN, C = 0.05, 0.002, 0.02
CORNER = (0.4, 0.4)

boundary = XMLPolyDataReader(FileName=[os.path.join(data, "lshape.vtp")])

# The old mesh, uniform, with the solution on it.
old = AdvancingFrontMesher(Input=boundary, SizeArray=["POINTS", "None"], TargetSize=H_MAX)
solution = PythonCalculator(Input=old, ArrayName="u", Expression=(
    "(lambda r, t: r**(2.0/3.0) * sin(2.0/3.0 * t))("
    "sqrt((inputs[0].Points[:,0]-0.4)**2 + (inputs[0].Points[:,1]-0.4)**2),"
    "mod(arctan2(inputs[0].Points[:,1]-0.4, inputs[0].Points[:,0]-0.4) - 1.5707963267948966,"
    " 6.283185307179586))"))

# The size field: h = C / |grad u|, clamped; on the old mesh's points, which
# become the mesher's size control points.
gradient = Gradient(Input=solution)
gradient.ScalarArray = ["POINTS", "u"]
gradient.ResultArrayName = "grad_u"
sized = Calculator(Input=gradient, ResultArrayName="MeshSize",
                   Function="min(%g, max(%g, %g / (mag(grad_u) + 1e-30)))" % (H_MAX, H_MIN, C))

# The new mesh: the same boundary, graded by the control points.
new = AdvancingFrontMesher(Input=boundary, Source=sized, SizeArray=["POINTS", "None"],
                           TargetSize=H_MAX)
# The solution carried over.
probed = SegmentTreeProbe(Input=new, Source=solution)
probed.UpdatePipeline()

old_mesh = servermanager.Fetch(solution)
new_mesh = servermanager.Fetch(probed)


def exact(x, y):
    r = math.hypot(x - CORNER[0], y - CORNER[1])
    t = (math.atan2(y - CORNER[1], x - CORNER[0]) - 0.5 * math.pi) % (2 * math.pi)
    return r ** (2.0 / 3.0) * math.sin(2.0 / 3.0 * t)


def edge_lengths_near(mesh, radius):
    """Shortest and mean edge length of triangles within `radius` of the corner."""
    lengths = []
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        p = [mesh.GetPoint(ids.GetId(k)) for k in range(3)]
        cx = sum(q[0] for q in p) / 3.0
        cy = sum(q[1] for q in p) / 3.0
        if math.hypot(cx - CORNER[0], cy - CORNER[1]) > radius:
            continue
        for k in range(3):
            a, b = p[k], p[(k + 1) % 3]
            lengths.append(math.hypot(a[0] - b[0], a[1] - b[1]))
    return min(lengths), sum(lengths) / len(lengths)


u = new_mesh.GetPointData().GetArray("u")
mask = new_mesh.GetPointData().GetArray("vtkValidPointMask")
worst = 0.0
for i in range(new_mesh.GetNumberOfPoints()):
    assert mask.GetTuple1(i) == 1, "point %d of the new mesh not found in the old one" % i
    x, y, _ = new_mesh.GetPoint(i)
    worst = max(worst, abs(u.GetTuple1(i) - exact(x, y)))

old_near = edge_lengths_near(old_mesh, 0.05)
new_near = edge_lengths_near(new_mesh, 0.05)
print("old mesh: %d triangles, edges near the corner %.4f (shortest) %.4f (mean)"
      % (old_mesh.GetNumberOfCells(), old_near[0], old_near[1]))
print("new mesh: %d triangles, edges near the corner %.4f (shortest) %.4f (mean)"
      % (new_mesh.GetNumberOfCells(), new_near[0], new_near[1]))
print("largest difference between the probed and the exact u: %.4f" % worst)

# The same step as a patch: only the old cells near the corner are remeshed
# (Patch Remesher); the rest of the old mesh stays as it is.
distance = Calculator(Input=sized, ResultArrayName="d",
                      Function="sqrt((coordsX-0.4)^2+(coordsY-0.4)^2)")
on_cells = PointDatatoCellData(Input=distance)
on_cells.PassPointData = 1
flagged = PythonCalculator(Input=on_cells, ArrayAssociation="Cell Data",
                           ArrayName="RemeshPatch", Expression="1 * (inputs[0].CellData['d'] < 0.2)")
patched = PatchRemesher(Input=flagged, PatchArray="RemeshPatch", SizeArray="MeshSize")
patched_mesh = servermanager.Fetch(patched)
remeshed = patched_mesh.GetCellData().GetArray("Remeshed")
kept = sum(1 for c in range(patched_mesh.GetNumberOfCells()) if remeshed.GetTuple1(c) == 0)
patch_near = edge_lengths_near(patched_mesh, 0.05)
print("patch step: %d triangles (%d kept from the old mesh), edges near the corner %.4f (mean)"
      % (patched_mesh.GetNumberOfCells(), kept, patch_near[1]))

# What the step must achieve (ctest runs this script): the new mesh is graded
# toward the singularity, and the solution arrived (the old mesh's own linear
# interpolation error of r^(2/3) at h = 0.05 is below 0.05).
assert new_near[1] < 0.5 * old_near[1], "the new mesh is not refined at the corner"
assert worst < 0.05, "the probed solution is off by %g" % worst
# The patch step keeps the old cells away from the corner and refines near it.
assert 0 < kept < old_mesh.GetNumberOfCells(), "the patch step kept %d cells" % kept
assert patch_near[1] < 0.5 * old_near[1], "the patch is not refined at the corner"

if output:
    SaveData(output, proxy=probed)
