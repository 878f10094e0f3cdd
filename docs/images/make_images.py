"""The ParaView pictures of docs/images, rendered with pvpython.

    xvfb-run -a pvpython make_images.py <plugin .so> <source dir> <output dir>

Writes contraction_quality.png, naca_leading_edge.png, holes_constraints.png
and probe_before_after.png into the output folder, prints each file's name
and its mesh's triangle count, and writes images.csv: each picture with the
numbers its label shows (test_images.sh compares a fresh images.csv with the
committed one, so a picture whose label no longer matches the code fails).
Debian's ParaView renders through X only, hence xvfb-run.
"""
import csv
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403

plugin, source, output = sys.argv[1], sys.argv[2], sys.argv[3]
LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(output, exist_ok=True)
data = os.path.join(source, "Data")

WIDTH = 1000
MANIFEST = "images.csv"
# (picture, what the number counts, number), in the order of the pictures.
label_numbers = []


def reader(name):
    return XMLPolyDataReader(FileName=[os.path.join(data, name)])


def new_view(height):
    view = CreateRenderView()
    view.ViewSize = [WIDTH, height]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.CameraParallelProjection = 1
    return view


def show_mesh(mesh, view, array=None, edge_color=(0.15, 0.15, 0.15)):
    display = Show(mesh, view)
    display.SetRepresentationType("Surface With Edges")
    display.EdgeColor = list(edge_color)
    display.LineWidth = 1.0
    if array:
        ColorBy(display, array)
    else:
        display.ColorArrayName = ["POINTS", ""]
        display.AmbientColor = display.DiffuseColor = [0.83, 0.9, 1.0]
    return display


def quality_colors(view, display, title, position, length, horizontal=True):
    lut = GetColorTransferFunction("Quality")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.7, 1.0)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    bar.TitleFontSize = 16
    bar.LabelFontSize = 14
    bar.RangeLabelFormat = "%-#.2f"
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Horizontal" if horizontal else "Vertical"
    bar.Position = position
    bar.ScalarBarLength = length
    bar.Visibility = 1
    display.SetScalarBarVisibility(view, True)
    return bar


def label(view, text, position, size=18):
    t = Text(Text=text)
    d = Show(t, view)
    d.Color = [0.0, 0.0, 0.0]
    d.FontSize = size
    d.WindowLocation = "Any Location"
    d.Position = position
    return t


def frame(view, center, half_width, aspect):
    """Parallel camera looking down z at center, half_width wide each side
    (after a first render, which would reset it)."""
    Render(view)
    view.CameraPosition = [center[0], center[1], 10.0]
    view.CameraFocalPoint = [center[0], center[1], 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelScale = half_width / aspect


def save(view, name, cells, numbers):
    """Saves the view as name; numbers are the (what, number) pairs its label
    shows, recorded for images.csv."""
    path = os.path.join(output, name)
    Render(view)
    SaveScreenshot(path, view, ImageResolution=view.ViewSize, TransparentBackground=0)
    shrink(path)
    label_numbers.extend((name, what, number) for what, number in numbers)
    print("%s: %d triangles" % (path, cells))


def write_manifest():
    with open(os.path.join(output, MANIFEST), "w", newline="") as f:
        f.write("# the numbers in the labels of the pictures made by make_images.py;"
                " docs/images/make_all.sh remakes both\n")
        rows = csv.writer(f, lineterminator="\n")
        rows.writerow(["picture", "label", "value"])
        rows.writerows(label_numbers)


def shrink(path, budget=250000):
    """Dense meshes' antialiased edges make large PNGs: above the budget, a
    palette of 256 colours (an octree's, which keeps smooth colour bars
    smooth where a median cut bands them) brings them down."""
    if os.path.getsize(path) <= budget:
        return
    try:
        from PIL import Image
    except ImportError:
        return
    image = Image.open(path).convert("RGB")
    image.quantize(colors=256, method=Image.Quantize.FASTOCTREE).save(path, optimize=True)


def triangles(proxy):
    proxy.UpdatePipeline()
    return proxy.GetDataInformation().GetNumberOfCells()


# The paper's 4:1 contraction, graded toward the re-entrant corner by the
# boundary's MeshSize array, coloured by each triangle's quality 2r/R.
contraction = AdvancingFrontMesher(Input=reader("contraction.vtp"),
                                   SizeArray=["POINTS", "MeshSize"])
n = triangles(contraction)
view = new_view(280)
d = show_mesh(contraction, view, ("CELLS", "Quality"), edge_color=(0.1, 0.1, 0.1))
# Colour bar and title in the empty corner above the narrow channel.
quality_colors(view, d, "Quality 2r/R", [0.6, 0.43], 0.33)
label(view, "4:1 contraction, %d triangles" % n, [0.6, 0.72], 16)
frame(view, (10.0, 2.0), 10.3, WIDTH / 280.0)
save(view, "contraction_quality.png", n, [("triangles", n)])
Delete(view)

# NACA 0012 in a far field: the leading edge, where the boundary's sizes are
# 200 times finer than the far field's.
naca = AdvancingFrontMesher(Input=reader("naca0012.vtp"), SizeArray=["POINTS", "MeshSize"])
n = triangles(naca)
view = new_view(600)
d = show_mesh(naca, view, ("CELLS", "Quality"))
# Colour bar and title inside the airfoil, which is empty.
quality_colors(view, d, "Quality 2r/R", [0.5, 0.36], 0.38)
label(view, "NACA 0012 leading edge\n(%d triangles in the whole mesh)" % n, [0.5, 0.53], 16)
frame(view, (0.055, 0.0), 0.065, WIDTH / 600.0)
save(view, "naca_leading_edge.png", n, [("triangles in the whole mesh", n)])
Delete(view)

# A square with two round holes and a rectangular one, plus two open
# polylines inside the domain that the mesh must conform to: a wave between
# the holes and a segment between the two circles.
wave = PolyLineSource()
wave.Points = [v for i in range(41)
               for v in (0.08 + 0.84 * i / 40.0,
                         0.51 + 0.035 * math.sin(2.0 * math.pi * 2.5 * i / 40.0), 0.0)]
segment = PolyLineSource()
segment.Points = [0.5, 0.06, 0.0, 0.5, 0.36, 0.0]
boundary = reader("square_holes.vtp")
domain = AppendGeometry(Input=[boundary, wave, segment])
holes = AdvancingFrontMesher(Input=domain, SizeArray=["POINTS", "None"], TargetSize=0.03)
n = triangles(holes)
view = new_view(1040)
show_mesh(holes, view, edge_color=(0.3, 0.3, 0.35))
for lines, color in ((boundary, (0.0, 0.0, 0.0)), (wave, (0.85, 0.1, 0.1)),
                     (segment, (0.85, 0.1, 0.1))):
    ld = Show(lines, view)
    ld.SetRepresentationType("Wireframe")
    ld.ColorArrayName = ["POINTS", ""]
    ld.AmbientColor = ld.DiffuseColor = list(color)
    ld.LineWidth = 3.0
label(view, "three holes (black) and two internal constraints (red): %d triangles" % n,
      [0.03, 0.955], 16)
frame(view, (0.5, 0.525), 0.52, WIDTH / 1040.0)
save(view, "holes_constraints.png", n, [("triangles", n)])
Delete(view)

# One adaptive step on the L-shape: u = r^(2/3) sin(2 theta / 3) around the
# re-entrant corner on a coarse old mesh, then probed onto a new mesh graded
# toward the corner (h = C / |grad u| at the old mesh's points, as in
# Examples/Python/adaptive_loop.py), shown side by side on one colour map.
lshape = reader("lshape.vtp")
old = AdvancingFrontMesher(Input=lshape, SizeArray=["POINTS", "None"], TargetSize=0.08)
solution = PythonCalculator(Input=old, ArrayName="u", Expression=(
    "(lambda r, t: r**(2.0/3.0) * sin(2.0/3.0 * t))("
    "sqrt((inputs[0].Points[:,0]-0.4)**2 + (inputs[0].Points[:,1]-0.4)**2),"
    "mod(arctan2(inputs[0].Points[:,1]-0.4, inputs[0].Points[:,0]-0.4) - 1.5707963267948966,"
    " 6.283185307179586))"))
gradient = Gradient(Input=solution)
gradient.ScalarArray = ["POINTS", "u"]
gradient.ResultArrayName = "grad_u"
sized = Calculator(Input=gradient, ResultArrayName="MeshSize",
                   Function="min(0.04, max(0.006, 0.02 / (mag(grad_u) + 1e-30)))")
new = AdvancingFrontMesher(Input=lshape, Source=sized, SizeArray=["POINTS", "None"],
                           TargetSize=0.04)
probed = SegmentTreeProbe(Input=new, Source=solution)
n_old, n_new = triangles(solution), triangles(probed)
moved = Transform(Input=probed)
moved.Transform.Translate = [1.2, 0.0, 0.0]
view = new_view(560)
lut = GetColorTransferFunction("u")
lut.ApplyPreset("Cool to Warm", True)
for mesh in (solution, moved):
    show_mesh(mesh, view, ("POINTS", "u"), edge_color=(0.25, 0.25, 0.25))
solution.UpdatePipeline()
lut.RescaleTransferFunction(*solution.PointData["u"].GetRange())
lut.AutomaticRescaleRangeMode = "Never"
bar = GetScalarBar(lut, view)
bar.Title = "u = r^(2/3) sin(2t/3)"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
bar.TitleFontSize = 16
bar.LabelFontSize = 14
bar.RangeLabelFormat = "%-#.2f"
bar.WindowLocation = "Any Location"
bar.Orientation = "Vertical"
bar.Position = [0.9, 0.15]
bar.ScalarBarLength = 0.6
bar.Visibility = 1
label(view, "old mesh: %d triangles, u computed" % n_old, [0.04, 0.92], 16)
label(view, "new mesh: %d triangles, u probed (SegmentTreeProbe)" % n_new, [0.47, 0.92], 16)
frame(view, (1.22, 0.5), 1.3, WIDTH / 560.0)
save(view, "probe_before_after.png", n_new,
     [("old mesh triangles", n_old), ("new mesh triangles", n_new)])
Delete(view)

write_manifest()
