"""Panel check, run inside the ParaView GUI by run_gui_test.sh: every proxy
the plugin's server-manager XML defines is created, shown in the Properties
panel with advanced properties on, and every property a user should see must
have a visible widget there, with its label and a tooltip from its
<Documentation>.

The proxies and properties come from Plugin/*.xml (and any ARM_EXTRA_XML
files) read now, so a new property is checked without editing this file.
Left out, as ParaView leaves them out: inputs (set with Change Input, not in
the panel), panel_visibility="never", information_only and is_internal
properties. A property hidden by a visibility decorator is checked after
its controlling check box is clicked to the state that shows it.
ParaView 5.11 makes no widget at all for some property types (an
IdTypeVectorProperty, for one), which only a look at the live panel finds.
Writers' properties (the Save Data dialog) are checked in the XML only.
"""
import glob
import os
import xml.etree.ElementTree as ET

import gui_support as gui
from gui_support import QTest, Qt, QtWidgets

from paraview import servermanager
import paraview.simple as simple

SOURCE_DIR = os.environ["ARM_SOURCE_DIR"]
DATA = os.path.join(SOURCE_DIR, "Data")

# Proxy groups that are not pipeline objects, and the ParaView filter whose
# panel offers them: (its group, its name, the XML name of its proxy property).
HOSTS = {"cell_locators": ("filters", "ResampleWithDataset", "CellLocator")}

# Writers show their properties in File > Save Data's Configure Writer
# dialog, which this test does not drive: their properties are checked in
# the XML only, for a type the 5.11 panels draw and a <Documentation>.
XML_ONLY_GROUPS = ("writers",)
DRAWN_TYPES = ("IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty",
               "ProxyProperty", "InputProperty")


def check_in_xml(proxy):
    failures = []
    for prop in proxy["shown"]:
        where = "%s (%s, %s): property %s (%s)" % (proxy["name"], proxy["group"],
                                                   os.path.basename(proxy["file"]), prop["name"],
                                                   prop["tag"])
        if prop["tag"] not in DRAWN_TYPES:
            failures.append("%s: ParaView 5.11 draws no widget for this type" % where)
        if not prop["doc"]:
            failures.append("%s has no <Documentation> for its tooltip" % where)
    return failures


def xml_files():
    files = sorted(glob.glob(os.path.join(SOURCE_DIR, "Plugin", "*.xml")))
    return files + [f for f in os.environ.get("ARM_EXTRA_XML", "").split(":") if f]


def documentation(element):
    doc = element.find("Documentation")
    return " ".join((doc.text or "").split()) if doc is not None else ""


def read_property(element):
    decorators = []
    for decorator in element.iter("PropertyWidgetDecorator"):
        if decorator.get("type") == "GenericDecorator" and decorator.get("mode") == "visibility":
            decorators.append(decorator.attrib)
    return {"name": element.get("name"), "tag": element.tag, "label": element.get("label"),
            "visibility": element.get("panel_visibility", "default"),
            "hidden": element.get("information_only") == "1" or element.get("is_internal") == "1",
            "doc": documentation(element), "decorators": decorators}


def read_proxies(files):
    """{(group, name): proxy description}, the properties of a base proxy
    (base_proxygroup/base_proxyname) included."""
    proxies = {}
    for path in files:
        for group in ET.parse(path).getroot().iter("ProxyGroup"):
            for element in group:
                if not element.get("name"):
                    continue
                hints = element.find("Hints")
                proxies[(group.get("name"), element.get("name"))] = {
                    "group": group.get("name"), "name": element.get("name"),
                    "label": element.get("label") or element.get("name"), "file": path,
                    "base": (element.get("base_proxygroup"), element.get("base_proxyname")),
                    "hints": hints if hints is not None else ET.Element("Hints"),
                    "inputs": [child for child in element if child.tag == "InputProperty"],
                    "own": [read_property(child) for child in element
                            if child.tag.endswith("Property") and child.tag != "InputProperty"]}

    def inherited(key, kind, name_of):
        proxy = proxies[key]
        base = inherited(proxy["base"], kind, name_of) if proxy["base"] in proxies else []
        own_names = {name_of(p) for p in proxy[kind]}
        return [p for p in base if name_of(p) not in own_names] + proxy[kind]
    for key, proxy in proxies.items():
        legacy_hidden = {h.get("name") for h in proxy["hints"].iter("Property")
                         if h.get("show") == "0"}
        proxy["all_inputs"] = inherited(key, "inputs", lambda i: i.get("name"))
        proxy["shown"] = [p for p in inherited(key, "own", lambda p: p["name"])
                          if p["visibility"] != "never" and not p["hidden"]
                          and p["name"] not in legacy_hidden]
    return proxies


def new_pipeline_proxy(group, name, registration, inputs):
    """Creates and registers a proxy as paraview.simple does, inputs set
    by XML property name."""
    controller = servermanager.ParaViewPipelineController()
    proxy = servermanager._getPyProxy(
        servermanager.ProxyManager().SMProxyManager.NewProxy(group, name))
    if proxy is None:
        raise RuntimeError("ParaView knows no proxy %s/%s: is the plugin loaded?" % (group, name))
    controller.PreInitializeProxy(proxy)
    for prop, value in inputs.items():
        proxy.SetPropertyWithName(prop, value)
    controller.PostInitializeProxy(proxy)
    controller.RegisterPipelineProxy(proxy, registration)
    return proxy


def sample_inputs():
    """A boundary (Data/contraction.vtp) and a mesh of it with a point array
    u, a tanh front at the middle of its x extent."""
    boundary = simple.XMLPolyDataReader(registrationName="boundary",
                                        FileName=[os.path.join(DATA, "contraction.vtp")])
    boundary.UpdatePipeline()
    x_min, x_max = boundary.GetDataInformation().GetBounds()[0:2]
    mesh = simple.AdvancingFrontMesher(registrationName="mesh", Input=boundary)
    solution = simple.Calculator(registrationName="solution", Input=mesh, ResultArrayName="u",
                                 Function="tanh(10*(coordsX-%g))" % ((x_min + x_max) / 2))
    solution.UpdatePipeline()
    return boundary, solution


def input_for(input_element, boundary, solution):
    types = [d.get("value") for d in input_element.iter("DataType")]
    return boundary if types == ["vtkPolyData"] else solution


def create(proxy, boundary, solution):
    """Creates proxy (or the pipeline object whose panel offers it), shows it
    in the Properties panel and returns the pqProxyWidget that holds proxy's
    own property widgets."""
    registration = "check_" + proxy["name"]
    if proxy["group"] == "filters":
        inputs = {i.get("name"): input_for(i, boundary, solution) for i in proxy["all_inputs"]
                  if i.find("Hints/Optional") is None}
        shown = new_pipeline_proxy("filters", proxy["name"], registration, inputs)
    elif proxy["group"] == "sources" and proxy["hints"].find("ReaderFactory") is not None:
        extension = proxy["hints"].find("ReaderFactory").get("extensions").split()[0]
        files = sorted(glob.glob(os.path.join(DATA, "*." + extension)))
        if not files:
            raise RuntimeError("no Data/*.%s file to open with %s" % (extension, proxy["name"]))
        shown = simple.OpenDataFile(files[0], registrationName=registration)
        if shown is None or shown.GetXMLName() != proxy["name"]:
            raise RuntimeError("opening %s made %s, not %s (ReaderFactory hint)" % (
                files[0], shown and shown.GetXMLName(), proxy["name"]))
    elif proxy["group"] in HOSTS:
        host_group, host_name, host_property = HOSTS[proxy["group"]]
        shown = new_pipeline_proxy(host_group, host_name, registration,
                                   {"SourceDataArrays": solution, "DestinationMesh": solution})
    else:
        raise RuntimeError("the test knows no panel that shows proxies of group '%s' (%s): add "
                           "one to HOSTS in check_panels.py" % (proxy["group"], proxy["name"]))
    simple.SetActiveSource(shown)
    panel = gui.source_panel(registration)
    if panel is None:
        raise RuntimeError("the Properties panel did not switch to %s" % registration)
    if proxy["group"] in HOSTS:
        panel = chosen_subproxy_panel(panel, HOSTS[proxy["group"]][2], proxy)
    return panel


def chosen_subproxy_panel(panel, host_property, proxy):
    """Picks proxy (by its label) in the host's proxy-list combo box and
    returns the panel of its properties shown below the combo box."""
    host = gui.property_widget(panel, host_property)
    combo = host.findChild(QtWidgets.QComboBox) if host else None
    if combo is None or combo.findText(proxy["label"]) < 0:
        choices = [combo.itemText(i) for i in range(combo.count())] if combo else []
        raise RuntimeError("%s: '%s' is not among the choices of %s: %s" % (
            proxy["name"], proxy["label"], host_property, choices))
    combo.setCurrentIndex(combo.findText(proxy["label"]))

    def chosen():
        shown = [w for w in host.findChildren(QtWidgets.QWidget, "ChosenProxyWidget")
                 if w.isVisible()]
        return shown[0] if len(shown) == 1 else None
    return gui.wait_for(chosen)


def reveal(panel, prop):
    """Clicks the check boxes that prop's visibility decorators depend on to
    the state that shows prop; returns what it could not do."""
    problems = []
    for decorator in prop["decorators"]:
        controller = gui.property_widget(panel, decorator.get("property"))
        box = controller.findChild(QtWidgets.QCheckBox) if controller else None
        if box is None:
            problems.append("its visibility depends on %s, which has no check box to click" %
                            decorator.get("property"))
            continue
        wanted = (decorator.get("value") != "0") != (decorator.get("inverse") == "1")
        if box.isChecked() != wanted:
            QTest.mouseClick(box, Qt.LeftButton, pos=box.rect().center())
            gui.pump()
    return problems


def shown_label(panel, widget):
    """The label a user sees for widget: the QLabel left of it in the panel's
    grid, or the text of its own check box."""
    layout = panel.layout()
    row, column, _, _ = layout.getItemPosition(layout.indexOf(widget))
    item = layout.itemAtPosition(row, 0) if column == 1 else None
    if item is not None and isinstance(item.widget(), QtWidgets.QLabel):
        return gui.plain_text(item.widget().text())
    box = widget.findChild(QtWidgets.QCheckBox)
    return box.text() if box is not None else ""


def check_property(proxy, panel, prop):
    where = "%s (%s, %s): property %s (%s)" % (
        proxy["label"], proxy["group"], os.path.basename(proxy["file"]), prop["name"], prop["tag"])
    widget = gui.property_widget(panel, prop["name"])
    if widget is None:
        hint = " (ParaView 5.11 makes none for an IdTypeVectorProperty: use IntVectorProperty)" \
            if prop["tag"] == "IdTypeVectorProperty" else ""
        return ["%s has no widget in the Properties panel%s" % (where, hint)]
    failures = ["%s: %s" % (where, problem) for problem in reveal(panel, prop)]
    if not gui.wait_for(lambda: widget.isVisible() and widget.width() > 0 and widget.height() > 0,
                        2.0):
        failures.append("%s has a widget (%s) that is not visible with advanced properties on"
                        % (where, gui.class_name(widget)))
    label = shown_label(panel, widget)
    if not label or (prop["label"] and label != prop["label"]):
        failures.append("%s shows the label '%s', expected '%s'"
                        % (where, label, prop["label"] or "a label"))
    tooltip = gui.plain_text(widget.toolTip())
    if not tooltip:
        failures.append("%s has no tooltip (give it a <Documentation>)" % where)
    elif prop["doc"] and not tooltip.startswith(" ".join(prop["doc"].split()[:6])):
        failures.append("%s: tooltip '%s...' is not its <Documentation> '%s...'"
                        % (where, tooltip[:60], prop["doc"][:60]))
    return failures


def check_menu(proxy):
    menu = proxy["hints"].find("ShowInMenu")
    if menu is None or gui.menu_action(menu.get("category"), proxy["label"]) is not None:
        return []
    return ["%s: no entry '%s' in Filters > %s (its ShowInMenu hint)"
            % (proxy["name"], proxy["label"], menu.get("category"))]


def test():
    gui.size_window()
    gui.load_plugins(simple)
    if not gui.show_advanced_properties():
        return ["the advanced-properties button of the Properties panel did not stay down"]
    proxies = read_proxies(xml_files())
    if not proxies:
        return ["no proxies found in " + ", ".join(xml_files())]
    boundary, solution = sample_inputs()
    failures = []
    for proxy in proxies.values():
        if proxy["group"] in XML_ONLY_GROUPS:
            proxy_failures = check_in_xml(proxy)
            gui.log("%-24s %-14s %2d properties checked in the XML: %s" % (
                proxy["name"], proxy["group"], len(proxy["shown"]),
                "ok" if not proxy_failures else "%d problems" % len(proxy_failures)))
            failures += proxy_failures
            continue
        try:
            panel = create(proxy, boundary, solution)
        except RuntimeError as error:
            failures.append("%s (%s): %s" % (proxy["name"], proxy["group"], error))
            continue
        found = [check_property(proxy, panel, prop) for prop in proxy["shown"]]
        found.append(check_menu(proxy))
        proxy_failures = [f for group in found for f in group]
        gui.log("%-24s %-14s %2d properties checked: %s" % (
            proxy["name"], proxy["group"], len(proxy["shown"]),
            "ok" if not proxy_failures else "%d problems" % len(proxy_failures)))
        failures += proxy_failures
    return failures


gui.run(test)
