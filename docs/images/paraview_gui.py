"""Startup script for the ParaView GUI (paraview --script=paraview_gui.py):
opens Data/contraction.vtp, applies Advancing Front Mesher and leaves the
mesher selected, so the Properties panel shows its properties.

The plugin comes from PV_PLUGIN_PATH; ARM_SOURCE_DIR names the source tree;
the script creates ARM_READY_FILE, if set, when it is done.
capture_paraview.sh sets all three.
"""
import os

from paraview.simple import *  # noqa: F401,F403

source = os.environ.get("ARM_SOURCE_DIR", os.getcwd())
boundary = XMLPolyDataReader(registrationName="contraction.vtp",
                             FileName=[os.path.join(source, "Data", "contraction.vtp")])
mesh = AdvancingFrontMesher(registrationName="AdvancingFrontMesher1", Input=boundary)
mesh.SizeArray = ["POINTS", "MeshSize"]

view = GetActiveViewOrCreate("RenderView")
Hide(boundary, view)
display = Show(mesh, view)
display.SetRepresentationType("Surface With Edges")
ColorBy(display, ("CELLS", "Quality"))
display.SetScalarBarVisibility(view, True)
view.OrientationAxesVisibility = 0
view.InteractionMode = "2D"
view.ResetCamera()
SetActiveSource(mesh)
Render(view)

# Tells capture_paraview.sh that the script is done: the GUI takes no mouse
# input while it runs.
ready = os.environ.get("ARM_READY_FILE")
if ready:
    open(ready, "w").close()
