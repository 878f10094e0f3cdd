"""What the GUI test scripts share: the live Qt widgets of the ParaView GUI
they run in, reached with PyQt5, and how a test reports its result.

The scripts run inside the `paraview` GUI (paraview --script=gui_main.py),
started by run_gui_test.sh, which passes in the environment:
  ARM_PLUGIN      the plugin .so to load
  ARM_SOURCE_DIR  the source tree (Plugin/*.xml, Data/)
  ARM_EXTRA_XML   extra server-manager XML files to load as plugins, ':'-separated
  ARM_RESULT      the file the result goes to; its last line is PASS or FAIL
  ARM_SCRIPT      the test script gui_main.py runs
Debian's python3-pyqt5 links the system Qt 5.15 that ParaView runs on, so
QApplication.instance() is ParaView's own application object.

ParaView 5.11 names a property's widget in the Properties panel after the
property's XML name (pqProxyWidget::createWidgets: the key without spaces)
and gives it the <Documentation> text as its tooltip (pqPropertyWidget).
"""
import html
import os
import re
import time
import traceback

_result = open(os.environ["ARM_RESULT"], "w")


def log(*words):
    print(*words, file=_result, flush=True)


def finish(failures):
    """Writes the verdict and ends ParaView at once: the GUI would otherwise
    stay open, waiting for a user."""
    for failure in failures:
        log("FAIL:", failure)
    log("PASS" if not failures else "FAIL")
    _result.close()
    os._exit(0 if not failures else 1)


def run(test):
    """Runs test(), which returns a list of failure messages; any exception
    is a failure too. Ends ParaView."""
    try:
        failures = test()
    except Exception:  # noqa: BLE001 - the traceback is the message
        failures = ["the test script raised:\n" + traceback.format_exc()]
    finish(failures)


try:
    from PyQt5 import QtCore, QtWidgets
    from PyQt5.QtTest import QTest
except ImportError as error:
    log("SKIP: PyQt5 is not importable in ParaView's Python (Debian: python3-pyqt5):", error)
    _result.close()
    os._exit(77)

app = QtWidgets.QApplication.instance()
Qt = QtCore.Qt


def pump(seconds=0.2):
    """Lets Qt handle its events (timers, repaints, deferred panel updates)."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        app.processEvents(QtCore.QEventLoop.AllEvents, 20)


def wait_for(condition, seconds=10.0):
    """Pumps events until condition() is true; returns its last value."""
    end = time.monotonic() + seconds
    value = condition()
    while not value and time.monotonic() < end:
        pump(0.05)
        value = condition()
    return value


def plain_text(rich):
    """The text a user reads in a label or tooltip given as HTML."""
    return re.sub(r"\s+", " ", html.unescape(re.sub(r"<[^>]*>", " ", rich or ""))).strip()


def class_name(widget):
    return widget.metaObject().className()


def main_window():
    for widget in app.topLevelWidgets():
        if isinstance(widget, QtWidgets.QMainWindow) and widget.objectName() == "pqClientMainWindow":
            return widget
    raise RuntimeError("no ParaView main window (QMainWindow 'pqClientMainWindow')")


def properties_panel():
    panel = main_window().findChild(QtWidgets.QWidget, "propertiesPanel")
    if panel is None:
        raise RuntimeError("no Properties panel (widget 'propertiesPanel')")
    return panel


def show_advanced_properties():
    """Presses the panel's gear button (advanced properties) if it is up."""
    button = properties_panel().findChild(QtWidgets.QToolButton, "AdvancedButton")
    if button is None:
        raise RuntimeError("no advanced-properties button in the Properties panel")
    if not button.isChecked():
        QTest.mouseClick(button, Qt.LeftButton)
        pump()
    return button.isChecked()


def source_panel(registration_name):
    """The pqProxyWidget of the Properties section once it shows the pipeline
    object registered as registration_name, or None."""
    panel = properties_panel()

    def shown():
        button = panel.findChild(QtWidgets.QWidget, "PropertiesButton")
        text = str(button.property("text")) if button is not None else ""
        frame = panel.findChild(QtWidgets.QWidget, "PropertiesFrame")
        widget = frame.findChild(QtWidgets.QWidget, "ProxyPanel") if frame else None
        if text == "Properties (%s)" % registration_name and widget is not None \
                and widget.isVisible():
            return widget
        return None
    return wait_for(shown)


def property_widget(proxy_widget, name):
    """The widget pqProxyWidget made for the property named name (its direct
    child of that objectName), or None."""
    for child in proxy_widget.children():
        if isinstance(child, QtWidgets.QWidget) and child.objectName() == name:
            return child
    return None


def combo_of(proxy_widget, name):
    """The combo box of the property widget named name, or None."""
    widget = property_widget(proxy_widget, name)
    return widget.findChild(QtWidgets.QComboBox) if widget is not None else None


def type_into(line_edit, text):
    """Replaces the text of a line edit with keystrokes and presses Return."""
    QTest.mouseClick(line_edit, Qt.LeftButton)
    line_edit.selectAll()
    QTest.keyClicks(line_edit, text)
    QTest.keyClick(line_edit, Qt.Key_Return)
    pump()


def apply_button():
    return properties_panel().findChild(QtWidgets.QPushButton, "Accept")


def click_apply():
    """Presses Apply with the mouse, as a user does; False when it is greyed out."""
    button = apply_button()
    if button is None or not button.isEnabled():
        return False
    QTest.mouseClick(button, Qt.LeftButton)
    pump(0.5)
    return True


def menu_action(menu_title, action_text):
    """The action action_text in the Filters menu's submenu menu_title, or None."""
    filters = main_window().findChild(QtWidgets.QMenu, "menuFilters")
    if filters is None:
        return None
    for action in filters.actions():
        submenu = action.menu()
        if submenu is not None and submenu.title().replace("&", "") == menu_title:
            for entry in submenu.actions():
                if entry.text().replace("&", "") == action_text:
                    return entry
    return None


def load_plugins(simple):
    """Loads the plugin and any extra XML plugins into this GUI."""
    simple.LoadPlugin(os.environ["ARM_PLUGIN"], remote=False, ns=vars(simple))
    for xml in filter(None, os.environ.get("ARM_EXTRA_XML", "").split(":")):
        simple.LoadPlugin(xml, remote=False, ns=vars(simple))


def size_window():
    window = main_window()
    window.resize(1400, 1000)
    pump()

