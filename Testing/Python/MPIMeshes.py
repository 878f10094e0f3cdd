"""Meshes and checks shared by the MPI tests (MPIProbe.py, MPIProbeServer.py).

Two different triangulations of the unit square, made without the mesher so
that every rank can make its own piece: a jittered grid triangulated by
vtkDelaunay2D. Point arrays "gid" (the point's index in the whole mesh),
"f" = 2x - 3y + 1 (linear: a probe must reproduce it exactly) and
"g" = x y^2 (not linear: a probe equals the serial probe only if it finds the
same cell or its twin); cell array "cid" (the cell's index in the whole mesh).

The ProgrammableSources of the tests call fill() with a mode:
- "first": the whole mesh on piece 0, nothing on the others (for
  RedistributeDataSet to distribute);
- "sectors": piece k of K holds the cells whose centroid's angle around the
  square's centre lies in the k-th of K equal sectors, so the pieces are cut
  across those of RedistributeDataSet and many points have their source cell
  on another rank;
- "sectors-nan-last": the same with a NaN coordinate on the last piece.
"""
import math
import random

from vtkmodules.vtkCommonCore import reference, vtkDoubleArray, vtkIdList, vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import (vtkGenericCell, vtkPolyData, vtkStaticCellLocator,
                                            vtkUnstructuredGrid)
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkFiltersCore import vtkAppendFilter, vtkDelaunay2D, vtkExtractCells


def f_exact(x, y):
    return 2.0 * x - 3.0 * y + 1.0


def square_mesh(n, seed):
    """A Delaunay triangulation of an n x n grid of the unit square whose
    interior points are moved at random by up to 0.3 / n (seeded)."""
    rng = random.Random(seed)
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = i / n, j / n
            if 0 < i < n:
                x += rng.uniform(-0.3, 0.3) / n
            if 0 < j < n:
                y += rng.uniform(-0.3, 0.3) / n
            points.InsertNextPoint(x, y, 0.0)
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    delaunay = vtkDelaunay2D()
    delaunay.SetInputData(cloud)
    append = vtkAppendFilter()
    append.SetInputConnection(delaunay.GetOutputPort())
    append.Update()
    mesh = vtkUnstructuredGrid()
    mesh.ShallowCopy(append.GetOutput())
    arrays = {name: vtkDoubleArray() for name in ("f", "g")}
    gid = vtkIdTypeArray()
    gid.SetName("gid")
    for name, array in arrays.items():
        array.SetName(name)
    for p in range(mesh.GetNumberOfPoints()):
        x, y, _ = mesh.GetPoint(p)
        arrays["f"].InsertNextValue(f_exact(x, y))
        arrays["g"].InsertNextValue(x * y * y)
        gid.InsertNextValue(p)
    for array in list(arrays.values()) + [gid]:
        mesh.GetPointData().AddArray(array)
    cid = vtkIdTypeArray()
    cid.SetName("cid")
    for c in range(mesh.GetNumberOfCells()):
        cid.InsertNextValue(c)
    mesh.GetCellData().AddArray(cid)
    return mesh


def sector_piece(mesh, piece, pieces):
    """The cells of mesh whose centroid lies in sector `piece` of `pieces`."""
    ids = []
    for c in range(mesh.GetNumberOfCells()):
        cell_points = mesh.GetCell(c).GetPoints()
        cx = sum(cell_points.GetPoint(k)[0] for k in range(3)) / 3.0 - 0.5
        cy = sum(cell_points.GetPoint(k)[1] for k in range(3)) / 3.0 - 0.5
        angle = math.atan2(cy, cx) % (2.0 * math.pi)
        if min(int(angle / (2.0 * math.pi) * pieces), pieces - 1) == piece:
            ids.append(c)
    id_list = vtkIdList()
    for c in ids:
        id_list.InsertNextId(c)
    extract = vtkExtractCells()
    extract.SetInputData(mesh)
    extract.SetCellList(id_list)
    extract.Update()
    return extract.GetOutput()


def announce_pieces(algorithm):
    """For a ProgrammableSource's RequestInformation script: it answers piece requests."""
    algorithm.GetOutputInformation(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)


def fill(algorithm, mode, n, seed):
    """For a ProgrammableSource's script: its output for the piece asked."""
    info = algorithm.GetOutputInformation(0)
    sddp = vtkStreamingDemandDrivenPipeline
    has = info.Has
    piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if has(sddp.UPDATE_PIECE_NUMBER()) else 0
    pieces = info.Get(sddp.UPDATE_NUMBER_OF_PIECES()) if has(sddp.UPDATE_NUMBER_OF_PIECES()) else 1
    output = algorithm.GetOutput()
    if mode == "first":
        output.ShallowCopy(square_mesh(n, seed) if piece == 0 else vtkUnstructuredGrid())
    elif mode in ("sectors", "sectors-nan-last"):
        mesh = sector_piece(square_mesh(n, seed), piece, pieces)
        if mode == "sectors-nan-last" and piece == pieces - 1:
            # Bad input on one rank only: its first point is not a number.
            points = vtkPoints()
            points.DeepCopy(mesh.GetPoints())
            points.SetPoint(0, math.nan, 0.5, 0.0)
            mesh.SetPoints(points)
        output.ShallowCopy(mesh)
    else:
        raise ValueError("unknown mode " + mode)


def add_partial_array(algorithm):
    """For a ProgrammableFilter's script: the input, with a point array
    "partial" on the last piece only (a probe must not sample it)."""
    info = algorithm.GetOutputInformation(0)
    sddp = vtkStreamingDemandDrivenPipeline
    piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
    has = info.Has
    pieces = info.Get(sddp.UPDATE_NUMBER_OF_PIECES()) if has(sddp.UPDATE_NUMBER_OF_PIECES()) else 1
    output = algorithm.GetOutput()
    output.ShallowCopy(algorithm.GetInput())
    if piece == pieces - 1:
        partial = vtkDoubleArray()
        partial.SetName("partial")
        partial.SetNumberOfTuples(output.GetNumberOfPoints())
        partial.Fill(1.0)
        output.GetPointData().AddArray(partial)


def source_script(folder, mode, n, seed):
    """The Script and ScriptRequestInformation of a ProgrammableSource that
    calls fill() from this file in `folder` (on whichever process runs it)."""
    prefix = "import sys\nsys.path.insert(0, %r)\nimport MPIMeshes\n" % folder
    return (prefix + "MPIMeshes.fill(self, %r, %d, %d)\n" % (mode, n, seed),
            prefix + "MPIMeshes.announce_pieces(self)\n")


def programmable(mode, n, seed):
    """A ProgrammableSource proxy (paraview.simple) whose output is fill()'s
    mesh: the scripts run fill() from this file on whichever process runs them."""
    import os
    from paraview.simple import ProgrammableSource
    script, information = source_script(os.path.dirname(os.path.abspath(__file__)), mode, n, seed)
    return ProgrammableSource(OutputDataSetType="vtkUnstructuredGrid", Script=script,
                              ScriptRequestInformation=information)


# Checks, on pieces fetched to one process.

def appended(datasets):
    append = vtkAppendFilter()
    for dataset in datasets:
        append.AddInputData(dataset)
    append.Update()
    return append.GetOutput()


def local_misses(input_piece, source_piece):
    """Points of input_piece in no cell of source_piece (as a rank-local probe would miss)."""
    if source_piece.GetNumberOfCells() == 0:
        return input_piece.GetNumberOfPoints()
    locator = vtkStaticCellLocator()
    locator.SetDataSet(source_piece)
    locator.BuildLocator()
    cell, pcoords, weights, sub = vtkGenericCell(), [0.0] * 3, [0.0] * 8, reference(0)
    return sum(1 for p in range(input_piece.GetNumberOfPoints())
               if locator.FindCell(input_piece.GetPoint(p), 1e-18, cell, sub, pcoords, weights) < 0)


def holds(cell, x, tol=1e-9):
    """Whether triangle `cell` holds point x (barycentric coordinates above -tol)."""
    a, b, c = (cell.GetPoints().GetPoint(k) for k in range(3))
    det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
    l1 = ((x[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (x[1] - a[1])) / det
    l2 = ((b[0] - a[0]) * (x[1] - a[1]) - (x[0] - a[0]) * (b[1] - a[1])) / det
    return min(l1, l2, 1.0 - l1 - l2) > -tol


def check_probe(result, whole_source, label):
    """Every point found, f exact, cid a source cell holding the point."""
    mask = result.GetPointData().GetArray("vtkValidPointMask")
    f = result.GetPointData().GetArray("f")
    cid = result.GetPointData().GetArray("cid")
    assert mask is not None and f is not None, label + ": arrays missing"
    found = sum(int(mask.GetTuple1(i)) for i in range(result.GetNumberOfPoints()))
    assert found == result.GetNumberOfPoints(), "%s: %d of %d points found" % (
        label, found, result.GetNumberOfPoints())
    for i in range(result.GetNumberOfPoints()):
        x = result.GetPoint(i)
        expected = f_exact(x[0], x[1])
        assert abs(f.GetValue(i) - expected) <= 1e-9 * max(1.0, abs(expected)), (label, i, x)
        if cid is not None:
            cell = whole_source.GetCell(int(cid.GetValue(i)))
            assert holds(cell, x), "%s: point %d %s not in its cell %d" % (
                label, i, x, cid.GetValue(i))
    return found


def same_values(a, b, names, label, tol=1e-12):
    """Arrays `names` of a and b equal point by point within tol (relative above 1)."""
    assert a.GetNumberOfPoints() == b.GetNumberOfPoints(), label + ": point counts differ"
    for name in names:
        va, vb = a.GetPointData().GetArray(name), b.GetPointData().GetArray(name)
        assert va is not None and vb is not None, "%s: %s missing" % (label, name)
        for i in range(a.GetNumberOfPoints()):
            x, y = va.GetTuple1(i), vb.GetTuple1(i)
            assert abs(x - y) <= tol * max(1.0, abs(x)), "%s: %s at point %d: %r vs %r" % (
                label, name, i, x, y)


def gathered_counts(controller, values):
    """The integers `values` of every rank, one list per rank, on every rank."""
    send, receive = vtkIdTypeArray(), vtkIdTypeArray()
    for value in values:
        send.InsertNextValue(value)
    controller.AllGather(send, receive)
    k = len(values)
    return [[receive.GetValue(r * k + i) for i in range(k)]
            for r in range(controller.GetNumberOfProcesses())]
