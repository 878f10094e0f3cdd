"""Main workflow in the ParaView GUI, run by run_gui_test.sh: Data/
contraction.vtp, Advancing Front Mesher from the Filters menu and Apply, a
Calculator making the point array u (a tanh front across the middle of the
channel) and one making v, then Adaptive Remesh from the Filters menu with Solution
Array and Target Number Of Points set in its panel widgets (picked in the
combo box, typed into the line edit) and the Apply button clicked. The
output must have the target's point count within 10%: this is what a user
gets from the panel, so it fails when a widget is missing or does not reach
the filter.
"""
import os

import gui_support as gui
from gui_support import QtWidgets

import paraview.simple as simple
from paraview import servermanager

TARGET_POINTS = 3000
TOLERANCE = 0.10


def create_from_menu(label):
    """Triggers Filters > Adaptive Remeshing > label on the active source;
    returns the new filter and the name ParaView gave it."""
    action = gui.menu_action("Adaptive Remeshing", label)
    if action is None:
        raise RuntimeError("no Filters > Adaptive Remeshing > %s menu entry" % label)
    if not action.isEnabled():
        raise RuntimeError("Filters > Adaptive Remeshing > %s is greyed out" % label)
    action.trigger()
    gui.pump()
    created = simple.GetActiveSource()
    return created, servermanager.ProxyManager().GetProxyName("sources", created)


def points(proxy):
    return proxy.GetDataInformation().GetNumberOfPoints()


def build_input():
    """contraction.vtp meshed by Advancing Front Mesher (menu, Apply), then
    u: a tanh front at the middle of the channel's x extent, and v = y,
    the active array, so the Solution Array combo box starts on v."""
    boundary = simple.OpenDataFile(os.path.join(os.environ["ARM_SOURCE_DIR"], "Data",
                                                "contraction.vtp"))
    simple.Show(boundary)
    simple.SetActiveSource(boundary)
    gui.pump()
    x_min, x_max = boundary.GetDataInformation().GetBounds()[0:2]
    mesh, name = create_from_menu("Advancing Front Mesher")
    if gui.source_panel(name) is None or not gui.click_apply():
        raise RuntimeError("Advancing Front Mesher: no Apply to click in its panel")
    if mesh.GetDataInformation().GetNumberOfCells() == 0:
        raise RuntimeError("Advancing Front Mesher made no cells from contraction.vtp")
    u = simple.Calculator(registrationName="u", Input=mesh, ResultArrayName="u",
                          Function="tanh(10*(coordsX-%g))" % ((x_min + x_max) / 2))
    v = simple.Calculator(registrationName="v", Input=u, ResultArrayName="v", Function="coordsY")
    simple.Show(v)
    simple.SetActiveSource(v)
    gui.pump()
    return v


def remesh_through_panel(solution):
    remesh, name = create_from_menu("Adaptive Remesh")
    panel = gui.source_panel(name)
    if panel is None:
        return ["Adaptive Remesh: the Properties panel did not show it"]
    combo = gui.combo_of(panel, "SolutionArray")
    if combo is None or combo.findText("u") < 0:
        return ["Adaptive Remesh: no 'u' in the Solution Array combo box"]
    gui.log("Solution Array combo box before the pick: '%s'" % combo.currentText())
    combo.setCurrentIndex(combo.findText("u"))
    target = gui.property_widget(panel, "TargetNumberOfPoints")
    edit = target.findChild(QtWidgets.QLineEdit) if target is not None else None
    if edit is None:
        return ["Adaptive Remesh: Target Number Of Points has no line edit in the panel"]
    gui.type_into(edit, str(TARGET_POINTS))
    if not gui.click_apply():
        return ["Adaptive Remesh: Apply was greyed out after editing its panel"]

    got_target = remesh.GetPropertyValue("TargetNumberOfPoints")
    got_array = list(remesh.SolutionArray)
    count = points(remesh)
    gui.log("Adaptive Remesh through the panel: TargetNumberOfPoints=%s SolutionArray=%s, "
            "%d points" % (got_target, got_array, count))
    failures = []
    if got_target != TARGET_POINTS:
        failures.append("Adaptive Remesh: typing %d into Target Number Of Points gave the "
                        "property %s" % (TARGET_POINTS, got_target))
    if got_array != ["POINTS", "u"]:
        failures.append("Adaptive Remesh: picking u in Solution Array gave %s" % got_array)
    if abs(count - TARGET_POINTS) > TOLERANCE * TARGET_POINTS:
        failures.append("Adaptive Remesh: %d output points for a target of %d (more than %d%% "
                        "off)" % (count, TARGET_POINTS, TOLERANCE * 100))
    return failures


def test():
    gui.size_window()
    gui.load_plugins(simple)
    return remesh_through_panel(build_input())


gui.run(test)
