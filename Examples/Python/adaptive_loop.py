"""The adaptive loop in pvpython with Adaptive Remesh: a solution on a mesh,
one Apply to a new mesh sized by the solution's interpolation error with the
solution carried over, and again.

The "solver" here is the exact corner singularity of the L-shape, u = r^(2/3)
sin(2 theta / 3) around the re-entrant corner (0.4, 0.4), theta measured from
the edge x = 0.4 (upward) through the domain's 270 degrees; a finite element
code would supply u instead (Examples/Python/lshape_convergence.py solves
the Poisson problem itself).

Three whole-domain steps for about 2,000 points, then one step in Patches
mode, which remeshes only where the sizes change and keeps the other cells.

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

CORNER = (0.4, 0.4)
TARGET = 2000
U = ("(lambda r, t: r**(2.0/3.0) * sin(2.0/3.0 * t))("
     "sqrt((inputs[0].Points[:,0]-0.4)**2 + (inputs[0].Points[:,1]-0.4)**2),"
     "mod(arctan2(inputs[0].Points[:,1]-0.4, inputs[0].Points[:,0]-0.4) - 1.5707963267948966,"
     " 6.283185307179586))")


def exact(x, y):
    r = math.hypot(x - CORNER[0], y - CORNER[1])
    t = (math.atan2(y - CORNER[1], x - CORNER[0]) - 0.5 * math.pi) % (2 * math.pi)
    return r ** (2.0 / 3.0) * math.sin(2.0 / 3.0 * t)


def mean_edge_near(mesh, radius):
    """Mean edge length of the triangles within `radius` of the corner."""
    total, count = 0.0, 0
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        p = [mesh.GetPoint(ids.GetId(k)) for k in range(3)]
        if math.hypot(sum(q[0] for q in p) / 3 - CORNER[0], sum(q[1] for q in p) / 3 - CORNER[1]) > radius:
            continue
        for k in range(3):
            a, b = p[k], p[(k + 1) % 3]
            total += math.hypot(a[0] - b[0], a[1] - b[1])
            count += 1
    return total / count


def carried_error(mesh):
    """Largest difference between the carried u and the exact one."""
    u = mesh.GetPointData().GetArray("u")
    return max(abs(u.GetTuple1(i) - exact(*mesh.GetPoint(i)[:2])) for i in range(mesh.GetNumberOfPoints()))


boundary = XMLPolyDataReader(FileName=[os.path.join(data, "lshape.vtp")])
mesh = AdvancingFrontMesher(Input=boundary, SizeArray=["POINTS", "None"], TargetSize=0.05)
first = servermanager.Fetch(mesh)
print("old mesh: %d points, edges near the corner %.4f"
      % (first.GetNumberOfPoints(), mean_edge_near(first, 0.05)))

# The loop: solve (here: evaluate u), then one Adaptive Remesh step.
for step in range(3):
    solution = PythonCalculator(Input=mesh, ArrayName="u", Expression=U)
    mesh = AdaptiveRemesh(Input=solution, SolutionArray=["POINTS", "u"], TargetNumberOfPoints=TARGET)
    new = servermanager.Fetch(mesh)
    error = carried_error(new)
    near = mean_edge_near(new, 0.05)
    print("step %d: %d points, edges near the corner %.4f, carried u within %.4f of the exact one"
          % (step + 1, new.GetNumberOfPoints(), near, error))
    # What each step must achieve (ctest runs this script): the count asked
    # within 10%, refinement at the singularity, and u carried over (linear
    # interpolation of r^(2/3) on the old mesh: well below 0.05).
    assert abs(new.GetNumberOfPoints() - TARGET) <= 0.1 * TARGET, "%d points" % new.GetNumberOfPoints()
    assert near < 0.5 * mean_edge_near(first, 0.05), "the mesh is not refined at the corner"
    assert error < 0.05, "the carried solution is off by %g" % error

# One more step in Patches mode: only the cells whose sizes change by more
# than the Patch Factor are remeshed (here: asked for twice the points).
solution = PythonCalculator(Input=mesh, ArrayName="u", Expression=U)
patched = AdaptiveRemesh(Input=solution, SolutionArray=["POINTS", "u"],
                         TargetNumberOfPoints=2 * TARGET, Mode="Patches")
result = servermanager.Fetch(patched)
remeshed = result.GetCellData().GetArray("Remeshed")
kept = sum(1 for c in range(result.GetNumberOfCells()) if remeshed.GetTuple1(c) == 0)
print("patches step: %d points, %d of %d cells kept, carried u within %.4f"
      % (result.GetNumberOfPoints(), kept, result.GetNumberOfCells(), carried_error(result)))
assert 0 < kept < result.GetNumberOfCells(), "the patches step kept %d cells" % kept
assert result.GetNumberOfPoints() > 1.3 * TARGET, "the patches step did not refine"
assert carried_error(result) < 0.05

if output:
    SaveData(output, proxy=mesh)
