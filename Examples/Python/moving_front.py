"""A sharp front moving across the unit square, remeshed in patches.

u = tanh((x - x0(t)) / 0.01) with x0 going from 0.2 to 0.8 in 20 steps. Each
step carries the mesh of the step before, evaluates u at the new time on it,
and remeshes with Adaptive Remesh in Patches mode (Mode 1): only the cells
whose size must change are remeshed, every other cell is kept as it is. The
same step is also remeshed whole (Mode 0) to compare the times.

Per step it prints the points and cells, the cells kept from the old mesh
(identical corners; a cell the filter's Remeshed array marks as kept must be
one) and their share of the area, the two times (no bar on them), the error
of the carried solution (u on the old mesh interpolated to the new points,
against the exact u there) and the quality (minimum angle, mean 2r/R) of
both meshes. It fails (exit code 1) when a cell marked kept is not an old
cell, no cell is kept, either mesh of a step misses a bar (minimum angle 30
degrees, mean quality 0.90, points within 10% of the target), or the mean
quality of the Patches meshes decays from the first quarter of the steps to
the last.

usage: pvpython --force-offscreen-rendering moving_front.py <plugin> [--csv steps.csv]
           [--steps N]
"""
import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lshape_convergence import mesh_arrays, polygon_source, with_solution  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.util import numpy_support  # noqa: E402

SQUARE = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
WIDTH = 0.01
X_START, X_END = 0.2, 0.8
TARGET_POINTS = 4000
# Whole-domain remeshes at the first time, from a uniform mesh of about a
# third of the target's points (one step refines sizes at most 4 times).
SETTLE_STEPS = 4
START_SIZE = 0.03

MIN_ANGLE_BAR = 30.0
MEAN_QUALITY_BAR = 0.90
POINT_COUNT_TOLERANCE = 0.10
QUALITY_DECAY_TOLERANCE = 0.005


def exact_u(points, x0):
    return np.tanh((points[:, 0] - x0) / WIDTH)


def triangle_quality(points, triangles):
    """Minimum angle (degrees) and 2r/R of each triangle."""
    p = points[triangles]
    edges = np.stack([p[:, 2] - p[:, 1], p[:, 0] - p[:, 2], p[:, 1] - p[:, 0]], axis=1)
    lengths = np.linalg.norm(edges, axis=2)  # opposite vertex 0, 1, 2
    area = 0.5 * np.abs(np.cross(edges[:, 1], edges[:, 2]))
    # The smallest angle is opposite the shortest edge: sin = 2 A / (b c).
    order = np.sort(lengths, axis=1)
    cos_min = (order[:, 1] ** 2 + order[:, 2] ** 2 - order[:, 0] ** 2) / (2 * order[:, 1] * order[:, 2])
    min_angle = np.degrees(np.arccos(np.clip(cos_min, -1.0, 1.0)))
    s = 0.5 * lengths.sum(axis=1)
    quality = 8.0 * area ** 2 / (s * np.prod(lengths, axis=1))
    return min_angle, quality


def cell_keys(points, triangles):
    """One hashable key per triangle: its corners' coordinates, sorted."""
    corners = points[triangles]  # (m, 3, 2)
    order = np.lexsort((corners[..., 1], corners[..., 0]), axis=1)
    ordered = np.take_along_axis(corners, order[..., None], axis=1)
    return [row.tobytes() for row in np.ascontiguousarray(ordered).reshape(len(triangles), -1)]


def remesh(source, mode):
    """Adaptive Remesh of the source in the mode; the new mesh and the time."""
    start = time.perf_counter()
    proxy = AdaptiveRemesh(Input=source, SolutionArray=["POINTS", "u"],
                           TargetNumberOfPoints=TARGET_POINTS, Mode=mode)
    grid = servermanager.Fetch(proxy)
    elapsed = time.perf_counter() - start
    Delete(proxy)
    if grid is None or grid.GetNumberOfPoints() == 0:
        raise RuntimeError("Adaptive Remesh (Mode %d) made no mesh" % mode)
    return grid, elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plugin")
    parser.add_argument("--csv")
    parser.add_argument("--steps", type=int, default=20)
    args = parser.parse_args()
    LoadPlugin(args.plugin, remote=False, ns=globals())

    boundary = polygon_source(SQUARE, START_SIZE)
    mesher = AdvancingFrontMesher(Input=boundary, SizeArray=["POINTS", "None"],
                                  TargetSize=START_SIZE)
    grid = servermanager.Fetch(mesher)
    for _ in range(SETTLE_STEPS):
        points, _ = mesh_arrays(grid)
        source = with_solution(grid, exact_u(points, X_START))
        grid, _ = remesh(source, 0)
        Delete(source)

    failures = []
    rows = []
    header = ("%4s %6s %6s %6s %6s %6s %8s %8s %7s %9s %9s %7s %6s | %6s %7s %6s"
              % ("step", "x0", "points", "cells", "kept", "area", "patch s", "whole s", "ratio",
                 "max|du|", "rms|du|", "minang", "meanq", "points", "minang", "meanq"))
    print("%-110s | the same step remeshed whole (Mode 0)" % "Patches mode (Mode 1)")
    print(header)
    points, triangles = mesh_arrays(grid)
    angle, quality = triangle_quality(points, triangles)
    print("%4d %6.3f %6d %6d %6s %6s %8s %8s %7s %9s %9s %7.2f %6.4f"
          % (0, X_START, len(points), len(triangles), "", "", "", "", "", "", "",
             angle.min(), quality.mean()))
    for step in range(1, args.steps + 1):
        x0 = X_START + (X_END - X_START) * step / args.steps
        old_points, old_triangles = mesh_arrays(grid)
        source = with_solution(grid, exact_u(old_points, x0))
        try:
            new, patch_time = remesh(source, 1)
            whole, whole_time = remesh(source, 0)
        except RuntimeError as error:
            failures.append("step %d: %s" % (step, error))
            break
        Delete(source)

        points, triangles = mesh_arrays(new)
        old_keys = set(cell_keys(old_points, old_triangles))
        same = np.array([key in old_keys for key in cell_keys(points, triangles)])
        kept = int(same.sum())
        # A new cell may happen to coincide with an old one; a cell the filter
        # marks as kept must be one.
        remeshed = new.GetCellData().GetArray("Remeshed")
        if remeshed is not None:
            marked_kept = numpy_support.vtk_to_numpy(remeshed) == 0
            if np.any(marked_kept & ~same):
                failures.append("step %d: Remeshed marks %d cells kept that are not old cells"
                                % (step, int(np.sum(marked_kept & ~same))))
        else:
            failures.append("step %d: the new mesh has no Remeshed cell array" % step)
        p = points[triangles]
        areas = 0.5 * np.abs(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]))
        kept_area = float(areas[same].sum() / areas.sum())

        carried = numpy_support.vtk_to_numpy(new.GetPointData().GetArray("u"))
        difference = np.abs(carried - exact_u(points, x0))
        angle, quality = triangle_quality(points, triangles)
        for name, mine in (("MinAngle", angle), ("Quality", quality)):
            array = new.GetCellData().GetArray(name)
            if array is not None and not np.allclose(numpy_support.vtk_to_numpy(array), mine,
                                                     atol=1e-6 * (100 if name == "MinAngle" else 1)):
                failures.append("step %d: the cell array %s differs from the triangles'" % (step, name))
        whole_angle, whole_quality = triangle_quality(*mesh_arrays(whole))
        row = dict(step=step, x0=x0, points=len(points), cells=len(triangles), kept=kept,
                   kept_area=kept_area,
                   patch_seconds=patch_time, whole_seconds=whole_time,
                   max_error=float(difference.max()),
                   rms_error=float(np.sqrt(np.mean(difference ** 2))),
                   min_angle=float(angle.min()), mean_quality=float(quality.mean()),
                   whole_points=whole.GetNumberOfPoints(), whole_min_angle=float(whole_angle.min()),
                   whole_mean_quality=float(whole_quality.mean()))
        rows.append(row)
        print("%4d %6.3f %6d %6d %6d %5.1f%% %8.3f %8.3f %7.2f %9.2e %9.2e %7.2f %6.4f | "
              "%6d %7.2f %6.4f"
              % (step, x0, row["points"], row["cells"], kept, 100 * kept_area,
                 patch_time, whole_time,
                 whole_time / patch_time, row["max_error"], row["rms_error"],
                 row["min_angle"], row["mean_quality"], row["whole_points"],
                 row["whole_min_angle"], row["whole_mean_quality"]))

        for mesh_name, misses, points_, angle_, quality_ in (
                ("patches", failures, row["points"], row["min_angle"], row["mean_quality"]),
                ("whole", failures, row["whole_points"], row["whole_min_angle"],
                 row["whole_mean_quality"])):
            if angle_ < MIN_ANGLE_BAR:
                misses.append("step %d (%s): minimum angle %.2f" % (step, mesh_name, angle_))
            if quality_ < MEAN_QUALITY_BAR:
                misses.append("step %d (%s): mean quality %.4f" % (step, mesh_name, quality_))
            if abs(points_ - TARGET_POINTS) > POINT_COUNT_TOLERANCE * TARGET_POINTS:
                misses.append("step %d (%s): %d points for a target of %d"
                              % (step, mesh_name, points_, TARGET_POINTS))
        if kept == 0:
            failures.append("step %d: no cell kept in Patches mode" % step)
        grid = new

    if rows:
        window = max(1, len(rows) // 4)
        first = np.mean([r["mean_quality"] for r in rows[:window]])
        last = np.mean([r["mean_quality"] for r in rows[-window:]])
        kept_share = np.mean([r["kept"] / r["cells"] for r in rows])
        speedup = np.median([r["whole_seconds"] / r["patch_seconds"] for r in rows])
        print("mean quality over the first %d steps %.4f, the last %d %.4f; cells kept %.1f%% "
              "on average; whole-domain time / patch time %.2f (median)"
              % (window, first, window, last, 100 * kept_share, speedup))
        if last < first - QUALITY_DECAY_TOLERANCE:
            failures.append("the mean quality decays from %.4f to %.4f" % (first, last))
    if args.csv and rows:
        with open(args.csv, "w") as f:
            keys = list(rows[0].keys())
            f.write(",".join(keys) + "\n")
            for r in rows:
                f.write(",".join("%.6g" % r[k] if isinstance(r[k], float) else str(r[k])
                                 for k in keys) + "\n")
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
