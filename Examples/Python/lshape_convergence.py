"""Finite-element convergence on the L-shape: uniform meshes against the
adaptive loop (Mesh Size From Solution inside Adaptive Remesh).

The problem: -Laplace u = 0 on (-1,1)^2 minus [0,1)x(-1,0], Dirichlet data
u = r^(2/3) sin(2 theta / 3) (theta from the positive x axis through the
domain, in [0, 3 pi / 2]), so u is the exact solution and its gradient is
singular like r^(-1/3) at the re-entrant corner. Linear elements, solved with
scipy on every mesh the plugin makes; the error is the H1 seminorm
|u - u_h|_1 against the exact gradient.

Uniform meshes converge like N^(-1/3) (the singularity caps the rate); a mesh
graded by the solution's recovered Hessian recovers the optimal N^(-1/2).
The script fails (exit code 1) when the adaptive loop misses its bars: the
fitted exponent over the four targets at most -0.47, the error at about 1,600
nodes at most 0.020 (FreeFEM's isotropic adaptmesh: 0.0198 with 1,602
vertices; uniform meshes need about 56,000 for that), and each target's last
mesh within 10% of its point count.

FreeFEM's points in the plot are the quoted numbers above unless --freefem
names a CSV of its own run (Testing/Benchmarks/FreeFem/lshape_adapt.edp,
columns sequence,target,step,nodes,h1_error; run_lshape.sh there makes it and
calls this script with it); then the plot shows FreeFEM's uniform sequence
and the last adaptmesh step of each target, and --csv gets its rows too.

usage: pvpython --force-offscreen-rendering lshape_convergence.py <plugin>
           <plot.png> [--csv numbers.csv] [--freefem freefem.csv]
(about 40 seconds on two cores)
"""
import argparse
import math
import sys

import numpy as np
import scipy.sparse
import scipy.sparse.linalg

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TRIANGLE, vtkCellArray, vtkPolyData

ALPHA = 2.0 / 3.0
CORNERS = [(-1.0, -1.0), (0.0, -1.0), (0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (-1.0, 1.0)]
# Each target's sequence starts from a uniform mesh of about a quarter of its
# nodes: one step refines the sizes by at most MaximumRefinement (4), so a
# far coarser start could not reach the count at the first steps.
TARGETS = {400: 0.2, 1600: 0.1, 6400: 0.05, 25600: 0.025}
ADAPTIVE_STEPS = 6
COARSE_SIZE = 0.2

# FreeFEM's numbers quoted when no CSV of a FreeFEM run is given: isotropic
# adaptmesh at 1,602 vertices, and the uniform mesh that reaches about that
# error.
QUOTED_FREEFEM_ADAPTIVE = (1602, 0.0198)
QUOTED_FREEFEM_UNIFORM = (56000, 0.0186)

# Bars the adaptive loop must pass.
MAX_EXPONENT = -0.47
MAX_ERROR_AT_1600 = 0.020
POINT_COUNT_TOLERANCE = 0.10


# ---------------------------------------------------------------- exact solution

def theta_of(x, y):
    return np.mod(np.arctan2(y, x), 2.0 * np.pi)


def exact_u(x, y):
    return np.hypot(x, y) ** ALPHA * np.sin(ALPHA * theta_of(x, y))


def exact_gradient(x, y):
    """grad r^a sin(a t) = a r^(a-1) (sin((a-1) t), cos((a-1) t))."""
    r = np.hypot(x, y)
    t = theta_of(x, y)
    scale = ALPHA * r ** (ALPHA - 1.0)
    return scale * np.sin((ALPHA - 1.0) * t), scale * np.cos((ALPHA - 1.0) * t)


# ------------------------------------------------------------ linear elements

def mesh_arrays(grid):
    """Points (n, 2) and triangles (m, 3) of a vtkUnstructuredGrid of triangles."""
    points = numpy_support.vtk_to_numpy(grid.GetPoints().GetData())[:, :2].astype(float)
    types = numpy_support.vtk_to_numpy(grid.GetCellTypesArray())
    if not np.all(types == VTK_TRIANGLE):
        raise RuntimeError("the mesh has cells other than triangles")
    cells = grid.GetCells()
    triangles = numpy_support.vtk_to_numpy(cells.GetConnectivityArray()).reshape(-1, 3)
    return points, triangles.astype(np.int64)


def shape_gradients(points, triangles):
    """Areas (m,) and the gradients of the three hat functions (m, 3, 2)."""
    p = points[triangles]
    e1 = p[:, 1] - p[:, 0]
    e2 = p[:, 2] - p[:, 0]
    twice_area = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    # grad lambda_i is the opposite edge turned by +90 degrees over 2 * signed area.
    opposite = np.stack([p[:, 2] - p[:, 1], p[:, 0] - p[:, 2], p[:, 1] - p[:, 0]], axis=1)
    grads = np.stack([-opposite[..., 1], opposite[..., 0]], axis=2) / twice_area[:, None, None]
    return 0.5 * twice_area, grads


def boundary_nodes(triangles):
    """Nodes on edges that belong to one triangle only."""
    edges = np.sort(triangles[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return np.unique(unique[counts == 1])


def solve_laplace(points, triangles, dirichlet):
    """P1 solution of -Laplace u = 0 with u = dirichlet(x, y) on the boundary."""
    n = len(points)
    area, grads = shape_gradients(points, triangles)
    local = area[:, None, None] * np.einsum("mik,mjk->mij", grads, grads)
    rows = np.repeat(triangles, 3, axis=1).ravel()
    cols = np.tile(triangles, (1, 3)).ravel()
    stiffness = scipy.sparse.csr_matrix((local.ravel(), (rows, cols)), shape=(n, n))
    fixed = boundary_nodes(triangles)
    free = np.setdiff1d(np.arange(n), fixed)
    u = np.zeros(n)
    u[fixed] = dirichlet(points[fixed, 0], points[fixed, 1])
    rhs = -stiffness[free][:, fixed] @ u[fixed]
    u[free] = scipy.sparse.linalg.spsolve(stiffness[free][:, free].tocsc(), rhs)
    return u


# ----------------------------------------------------------------- the error

def triangle_rule(order):
    """Conical product Gauss rule on the reference triangle, exact to degree
    2 * order - 1: barycentric coordinates (q, 3) and weights summing to 1."""
    g, w = np.polynomial.legendre.leggauss(order)
    s = 0.5 * (g + 1.0)
    w = 0.5 * w
    a, b = np.meshgrid(s, s, indexing="ij")
    wa, wb = np.meshgrid(w, w, indexing="ij")
    # (a, b) in the unit square onto the triangle: x = a, y = b (1 - a).
    x = a.ravel()
    y = (b * (1.0 - a)).ravel()
    weights = (wa * wb * (1.0 - a)).ravel() * 2.0
    return np.stack([1.0 - x - y, x, y], axis=1), weights


RULE = triangle_rule(8)


def integrate_squared_difference(vertices, gradient_h, exact_grad):
    """sum over triangles of int |exact_grad - gradient_h|^2; vertices (m, 3, 2)."""
    bary, weights = RULE
    q = np.einsum("qi,mik->mqk", bary, vertices)
    gx, gy = exact_grad(q[..., 0], q[..., 1])
    d2 = (gx - gradient_h[:, None, 0]) ** 2 + (gy - gradient_h[:, None, 1]) ** 2
    e1 = vertices[:, 1] - vertices[:, 0]
    e2 = vertices[:, 2] - vertices[:, 0]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    return float(np.sum(area * (d2 @ weights)))


def distance_to_origin(vertices):
    """Distance from (0, 0) to each triangle (m, 3, 2): 0 inside or on it."""
    best = np.full(len(vertices), np.inf)
    inside = np.ones(len(vertices), dtype=bool)
    area_sign = np.sign(np.cross(vertices[:, 1] - vertices[:, 0], vertices[:, 2] - vertices[:, 0]))
    for i in range(3):
        a, b = vertices[:, i], vertices[:, (i + 1) % 3]
        ab = b - a
        t = np.clip(np.einsum("mk,mk->m", -a, ab) / np.einsum("mk,mk->m", ab, ab), 0.0, 1.0)
        best = np.minimum(best, np.hypot(*(a + t[:, None] * ab).T))
        inside &= np.sign(np.cross(ab, -a)) * area_sign >= 0
    return np.where(inside, 0.0, best)


def h1_error(points, triangles, uh, exact_grad, corner_levels=14):
    """|u - u_h|_1. Triangles within one diameter of the corner (0, 0) are split
    in four, recursively up to corner_levels times, so the rule never spans
    the singular gradient at a size comparable to its distance."""
    _, grads = shape_gradients(points, triangles)
    gradient_h = np.einsum("mi,mik->mk", uh[triangles], grads)
    vertices = points[triangles]
    total = 0.0
    for _ in range(corner_levels):
        diameter = np.max(np.linalg.norm(vertices - np.roll(vertices, 1, axis=1), axis=2), axis=1)
        near = distance_to_origin(vertices) < diameter
        total += integrate_squared_difference(vertices[~near], gradient_h[~near], exact_grad)
        if not near.any():
            return math.sqrt(total)
        v, g = vertices[near], gradient_h[near]
        m = 0.5 * (v + np.roll(v, -1, axis=1))  # midpoints of edges 01, 12, 20
        vertices = np.concatenate([
            np.stack([v[:, 0], m[:, 0], m[:, 2]], axis=1),
            np.stack([m[:, 0], v[:, 1], m[:, 1]], axis=1),
            np.stack([m[:, 2], m[:, 1], v[:, 2]], axis=1),
            np.stack([m[:, 0], m[:, 1], m[:, 2]], axis=1)])
        gradient_h = np.tile(g, (4, 1))
    total += integrate_squared_difference(vertices, gradient_h, exact_grad)
    return math.sqrt(total)


def fitted_exponent(nodes, errors):
    return float(np.polyfit(np.log(nodes), np.log(errors), 1)[0])


# ------------------------------------------------------------------ pipeline

def polygon_source(corners, size):
    """A pipeline source of one closed polyline through the corners (counter-
    clockwise) with a MeshSize point array."""
    boundary = vtkPolyData()
    points = vtkPoints()
    for x, y in corners:
        points.InsertNextPoint(x, y, 0.0)
    boundary.SetPoints(points)
    loop = vtkCellArray()
    loop.InsertNextCell(len(corners) + 1)
    for i in list(range(len(corners))) + [0]:
        loop.InsertCellPoint(i)
    boundary.SetLines(loop)
    sizes = numpy_support.numpy_to_vtk(np.full(len(corners), size), deep=1)
    sizes.SetName("MeshSize")
    boundary.GetPointData().AddArray(sizes)
    producer = PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(boundary)
    return producer


def with_solution(grid, u):
    """A pipeline source of the mesh with u as a point array."""
    copy = grid.NewInstance()
    copy.ShallowCopy(grid)
    array = numpy_support.numpy_to_vtk(u, deep=1)
    array.SetName("u")
    copy.GetPointData().AddArray(array)
    producer = PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(copy)
    return producer


def uniform_mesh(boundary, size):
    mesher = AdvancingFrontMesher(Input=boundary, SizeArray=["POINTS", "None"], TargetSize=size)
    grid = servermanager.Fetch(mesher)
    Delete(mesher)
    return grid


def solve_and_measure(grid):
    points, triangles = mesh_arrays(grid)
    uh = solve_laplace(points, triangles, exact_u)
    return points, triangles, uh, h1_error(points, triangles, uh, exact_gradient)


def check_error_routine(boundary, sizes):
    """On u = x^2 + y^2 the H1 error of the P1 interpolant falls as h; on the
    L-shape problem the P1 solution is at least as close as the interpolant
    (Galerkin orthogonality), so the two must agree in order."""
    errors, hs = [], []
    for size in sizes:
        grid = uniform_mesh(boundary, size)
        points, triangles = mesh_arrays(grid)
        interpolant = points[:, 0] ** 2 + points[:, 1] ** 2
        errors.append(h1_error(points, triangles, interpolant,
                               lambda x, y: (2.0 * x, 2.0 * y)))
        hs.append(size)
        uh = solve_laplace(points, triangles, exact_u)
        solved = h1_error(points, triangles, uh, exact_gradient)
        interpolated = h1_error(points, triangles, exact_u(points[:, 0], points[:, 1]),
                                exact_gradient)
        if solved > interpolated * (1.0 + 1e-9):
            raise AssertionError("h = %g: the P1 solution's error %.6g exceeds the interpolant's "
                                 "%.6g" % (size, solved, interpolated))
    slope = float(np.polyfit(np.log(hs), np.log(errors), 1)[0])
    print("error routine: |x^2+y^2 - I_h|_1 at h = %s: %s, slope %.3f"
          % (", ".join("%g" % h for h in hs), ", ".join("%.4g" % e for e in errors), slope))
    return slope


def adaptive_sequence(boundary, target):
    """ADAPTIVE_STEPS remeshes from a coarse uniform mesh, solving on each."""
    grid = uniform_mesh(boundary, TARGETS[target])
    _, _, uh, error = solve_and_measure(grid)
    history = [(grid.GetNumberOfPoints(), error)]
    for _ in range(ADAPTIVE_STEPS):
        source = with_solution(grid, uh)
        remesh = AdaptiveRemesh(Input=source, SolutionArray=["POINTS", "u"],
                                TargetNumberOfPoints=target)
        grid = servermanager.Fetch(remesh)
        Delete(remesh)
        Delete(source)
        _, _, uh, error = solve_and_measure(grid)
        history.append((grid.GetNumberOfPoints(), error))
    return history


# ------------------------------------------------------------------ FreeFEM

def read_freefem(path):
    """FreeFEM's uniform sequence [(nodes, error)] and adaptive sequences
    {target: [(nodes, error)]} from lshape_adapt.edp's CSV."""
    uniform, adaptive = [], {}
    with open(path) as f:
        header = f.readline().strip().split(",")
        if header != ["sequence", "target", "step", "nodes", "h1_error"]:
            raise RuntimeError("%s: the header is %s, not sequence,target,step,nodes,h1_error"
                               % (path, ",".join(header)))
        for line in f:
            sequence, target, _, nodes, error = line.strip().split(",")
            point = (int(nodes), float(error))
            if sequence == "uniform":
                uniform.append(point)
            elif sequence == "adaptive":
                adaptive.setdefault(int(target), []).append(point)
    if not uniform or not adaptive:
        raise RuntimeError("%s: no uniform or no adaptive rows" % path)
    return uniform, adaptive


# ---------------------------------------------------------------------- main

def write_plot(path, uniform, adaptive, uniform_slope, adaptive_slope, freefem=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 4.5), dpi=100)
    n, e = zip(*uniform)
    ax.loglog(n, e, "o-", color="tab:blue", label="uniform, slope %.2f" % uniform_slope)
    for k, history in enumerate(adaptive.values()):
        hn, he = zip(*history)
        ax.loglog(hn, he, ".:", color="tab:gray", linewidth=0.8, markersize=4,
                  label="adaptive steps from a uniform mesh" if k == 0 else None)
    last = [history[-1] for history in adaptive.values()]
    ln, le = zip(*last)
    ax.loglog(ln, le, "s-", color="tab:red",
              label="adaptive (last of %d steps), slope %.2f" % (ADAPTIVE_STEPS, adaptive_slope))
    if freefem is None:
        (an, ae), (un, ue) = QUOTED_FREEFEM_ADAPTIVE, QUOTED_FREEFEM_UNIFORM
        ax.loglog([an], [ae], "^", color="tab:green",
                  label="FreeFEM adaptmesh, quoted (%s, %.4g)" % (f"{an:,}", ae))
        ax.loglog([un], [ue], "v", color="tab:green", markerfacecolor="none",
                  label="FreeFEM uniform, quoted (%s, %.4g)" % (f"{un:,}", ue))
    else:
        ff_uniform, ff_adaptive = freefem
        n, e = zip(*ff_uniform)
        ax.loglog(n, e, "v--", color="tab:green", markerfacecolor="none",
                  label="FreeFEM uniform, slope %.2f" % fitted_exponent(n, e))
        n, e = zip(*[history[-1] for history in ff_adaptive.values()])
        ax.loglog(n, e, "^-", color="tab:green",
                  label="FreeFEM adaptmesh iso (last of %d steps), slope %.2f"
                  % (len(next(iter(ff_adaptive.values()))) - 1, fitted_exponent(n, e)))
    ax.set_xlabel("nodes N")
    ax.set_ylabel("|u - u_h|_1")
    ax.set_title("L-shape, u = r^(2/3) sin(2t/3), linear elements")
    ax.grid(True, which="both", linewidth=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def write_csv(path, uniform, adaptive, freefem=None):
    """The plot's numbers; FreeFEM's, when read from a CSV, as the sequences
    freefem_uniform and freefem_adaptive."""
    with open(path, "w") as f:
        f.write("sequence,target,step,nodes,h1_error\n")
        for step, (n, e) in enumerate(uniform):
            f.write("uniform,,%d,%d,%.6g\n" % (step, n, e))
        for target, history in adaptive.items():
            for step, (n, e) in enumerate(history):
                f.write("adaptive,%d,%d,%d,%.6g\n" % (target, step, n, e))
        if freefem is not None:
            ff_uniform, ff_adaptive = freefem
            for step, (n, e) in enumerate(ff_uniform):
                f.write("freefem_uniform,,%d,%d,%.6g\n" % (step, n, e))
            for target, history in ff_adaptive.items():
                for step, (n, e) in enumerate(history):
                    f.write("freefem_adaptive,%d,%d,%d,%.6g\n" % (target, step, n, e))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plugin")
    parser.add_argument("plot")
    parser.add_argument("--csv")
    parser.add_argument("--freefem", metavar="CSV",
                        help="FreeFEM's points from this CSV (lshape_adapt.edp's) instead of "
                        "the quoted numbers")
    args = parser.parse_args()
    freefem = read_freefem(args.freefem) if args.freefem else None
    LoadPlugin(args.plugin, remote=False, ns=globals())

    boundary = polygon_source(CORNERS, COARSE_SIZE)
    failures = []

    slope = check_error_routine(boundary, [0.2, 0.1, 0.05])
    if not 0.9 < slope < 1.1:
        failures.append("the error routine's slope on x^2+y^2 is %.3f, not 1" % slope)

    sizes = [0.2 / 2 ** k for k in range(5)]
    uniform = []
    print("uniform meshes\n  %8s %8s %10s" % ("size", "nodes", "|e|_1"))
    for size in sizes:
        grid = uniform_mesh(boundary, size)
        error = solve_and_measure(grid)[3]
        uniform.append((grid.GetNumberOfPoints(), error))
        print("  %8.5f %8d %10.5f" % (size, uniform[-1][0], error))
    uniform_slope = fitted_exponent(*zip(*uniform))
    print("  fitted exponent %.3f (expected about -1/3)" % uniform_slope)
    if not -0.40 < uniform_slope < -0.28:
        failures.append("the uniform exponent is %.3f, not about -1/3" % uniform_slope)

    targets = list(TARGETS)
    adaptive = {}
    for target in targets:
        history = adaptive_sequence(boundary, target)
        adaptive[target] = history
        print("adaptive, target %d nodes: %s" % (target, ", ".join(
            "%d: %.5f" % step for step in history)))
        nodes = history[-1][0]
        if abs(nodes - target) > POINT_COUNT_TOLERANCE * target:
            failures.append("target %d: the last mesh has %d nodes" % (target, nodes))
    last = [adaptive[t][-1] for t in targets]
    adaptive_slope = fitted_exponent(*zip(*last))
    print("adaptive, last step of each target\n  %8s %8s %10s" % ("target", "nodes", "|e|_1"))
    for target, (n, e) in zip(targets, last):
        print("  %8d %8d %10.5f" % (target, n, e))
    print("  fitted exponent %.3f (bar %.2f; N^-0.5 is optimal)" % (adaptive_slope, MAX_EXPONENT))
    if freefem is not None:
        ff_uniform, ff_adaptive = freefem
        print("FreeFEM (%s)\n  %8s %8s %10s" % (args.freefem, "target", "nodes", "|e|_1"))
        for target, history in ff_adaptive.items():
            print("  %8d %8d %10.5f" % ((target,) + history[-1]))
        print("  adaptmesh exponent %.3f, uniform exponent %.3f"
              % (fitted_exponent(*zip(*[h[-1] for h in ff_adaptive.values()])),
                 fitted_exponent(*zip(*ff_uniform))))
    if adaptive_slope > MAX_EXPONENT:
        failures.append("the adaptive exponent %.3f is above %.2f" % (adaptive_slope, MAX_EXPONENT))
    error_1600 = adaptive[1600][-1][1]
    if freefem is None:
        peer = "FreeFEM adaptmesh %.4g at %s, quoted" % (QUOTED_FREEFEM_ADAPTIVE[1],
                                                       f"{QUOTED_FREEFEM_ADAPTIVE[0]:,}")
    else:
        peer = "FreeFEM adaptmesh in this run: %s" % ", ".join(
            "%.4g at %s" % (history[-1][1], f"{history[-1][0]:,}")
            for history in freefem[1].values())
    print("  error at %d nodes: %.5f (bar %.3f; %s)"
          % (adaptive[1600][-1][0], error_1600, MAX_ERROR_AT_1600, peer))
    if error_1600 > MAX_ERROR_AT_1600:
        failures.append("the error at %d nodes is %.5f, above %.3f"
                        % (adaptive[1600][-1][0], error_1600, MAX_ERROR_AT_1600))

    write_plot(args.plot, uniform, adaptive, uniform_slope, adaptive_slope, freefem)
    if args.csv:
        write_csv(args.csv, uniform, adaptive, freefem)
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
