"""A Solution Array set from Python in the ParaView GUI, run by
run_gui_test.sh: Adaptive Remesh's panel must show the array the script
chose ("u") in its combo box, and Apply from the panel must keep it.

Two orders, both common in scripts: the input has run before the filter is
made (its arrays are known), and the whole pipeline is built first (they are
not). In the second, the panel widget exists (paraview.simple makes a new
filter the active source) while its list is empty (no arrays known, no
default name, no none_string), and ParaView 5.11's array combo box
(pqArraySelectorPropertyWidget::setArray) loses the name: it adds "u (?)" to
the empty combo box, Qt makes that item current and signals it before the
item's data is set, so the widget keeps an empty name. The combo box turns
blank once the arrays arrive, and the next Apply writes the empty name to
the property. A none_string on the ArrayListDomain keeps the list from
being empty and the name from being lost.

The input carries u and the active array v, so the domain's own default
(v) is never u: only the script's choice can make the combo box show u.
"""
import os

import gui_support as gui
from gui_support import QtWidgets

import paraview.simple as simple

TARGET_POINTS = 3000


def two_arrays(name, boundary):
    """A mesh of the boundary with point arrays u (a tanh front at the middle
    of its x extent) and v = y, v the active one."""
    x_min, x_max = boundary.GetDataInformation().GetBounds()[0:2]
    mesh = simple.AdvancingFrontMesher(registrationName=name + "_mesh", Input=boundary)
    u = simple.Calculator(registrationName=name + "_u", Input=mesh, ResultArrayName="u",
                          Function="tanh(10*(coordsX-%g))" % ((x_min + x_max) / 2))
    return simple.Calculator(registrationName=name + "_v", Input=u, ResultArrayName="v",
                             Function="coordsY")


def check_order(boundary, name, input_runs_first):
    """Sets SolutionArray = u from Python, shows the filter in the panel,
    then types a target into the panel and clicks Apply."""
    order = "input run first" if input_runs_first else "pipeline built first"
    solution = two_arrays(name, boundary)
    if input_runs_first:
        solution.UpdatePipeline()
    remesh = simple.AdaptiveRemesh(registrationName=name, Input=solution)
    remesh.SolutionArray = ["POINTS", "u"]
    simple.SetActiveSource(remesh)
    panel = gui.source_panel(name)
    if panel is None:
        return ["Adaptive Remesh (%s): the Properties panel did not show it" % order]
    solution.UpdatePipeline()
    gui.pump()
    combo = gui.combo_of(panel, "SolutionArray")
    shown = combo.currentText() if combo is not None else None
    failures = []
    if shown != "u":
        failures.append("Adaptive Remesh (%s): SolutionArray=['POINTS','u'] set from Python shows "
                        "as '%s' in the Solution Array combo box, not 'u'" % (order, shown))

    edit = gui.property_widget(panel, "TargetNumberOfPoints").findChild(QtWidgets.QLineEdit)
    gui.type_into(edit, str(TARGET_POINTS))
    if not gui.click_apply():
        return failures + ["Adaptive Remesh (%s): Apply greyed out after an edit" % order]
    applied = list(remesh.SolutionArray)
    gui.log("%s: the combo box shows '%s'; after a panel edit and Apply SolutionArray is %s"
            % (order, shown, applied))
    if applied != ["POINTS", "u"]:
        failures.append("Adaptive Remesh (%s): after a panel edit and Apply, SolutionArray is "
                        "%s, not u: with no name the filter takes the active array (v)" % (order, applied))
    return failures


def test():
    gui.size_window()
    gui.load_plugins(simple)
    boundary = simple.XMLPolyDataReader(
        registrationName="boundary",
        FileName=[os.path.join(os.environ["ARM_SOURCE_DIR"], "Data", "contraction.vtp")])
    boundary.UpdatePipeline()
    return (check_order(boundary, "after_run", input_runs_first=True)
            + check_order(boundary, "before_run", input_runs_first=False))


gui.run(test)
