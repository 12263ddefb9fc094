# SPDX-License-Identifier: BSD-3-Clause
"""Checks run inside the ParaView GUI process, between the events of an XML
playback (gui_test.py runs `paraview --test-script=...`).

An XML test calls them through the Python shell:

    <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget"
             command="executeCommand" arguments="import gui_checks as g; g.mesher_applied()" />

Every check appends {"what", "ok", "detail"} to the JSON report named by
$ODT_GUI_REPORT (rewritten after each check, so a crash keeps what was
checked); an exception in a check is a failed check with its traceback.
gui_test.py prints the report and fails the test on any failed check or
when done() was never reached. Widgets are read with PyQt5 (Debian's
python3-pyqt5 wraps the GUI's own Qt objects: same Qt libraries), proxies
with paraview.simple; nothing here clicks or types: the XML does that.
"""
import functools
import json
import os
import time
import traceback
import xml.etree.ElementTree as ET

from paraview import servermanager
from paraview import simple

_REPORT = os.environ.get("ODT_GUI_REPORT", "gui_report.json")
_checks = []
_state = {}


def _save():
    with open(_REPORT, "w") as f:
        json.dump(_checks, f, indent=1)


def check(ok, what, detail=""):
    _checks.append({"what": what, "ok": bool(ok), "detail": str(detail)})
    _save()
    return bool(ok)


def guarded(fn):
    """A check function whose exception is a failed check, not a silent console traceback."""
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except Exception:
            check(False, "%s ran without an exception" % fn.__name__, traceback.format_exc())
    return wrapper


# ---------------------------------------------------------------- Qt access
def _qt():
    from PyQt5 import QtWidgets
    return QtWidgets


def widget(path):
    """The widget at a pqObjectNaming-like path of object names (no numbered
    unnamed children), e.g. "pqClientMainWindow/outputWidgetDock"."""
    QtWidgets = _qt()
    names = path.split("/")
    current = None
    for top in QtWidgets.QApplication.instance().topLevelWidgets():
        if top.objectName() == names[0]:
            current = top
            break
    for name in names[1:]:
        if current is None:
            return None
        current = next((c for c in current.children() if c.objectName() == name), None)
    return current


def wait_for(condition, seconds=30.0):
    """Processes Qt events until condition() is true or `seconds` pass (the
    machine is shared and slow: waits, never a fixed sleep)."""
    QtWidgets = _qt()
    end = time.monotonic() + seconds
    while True:
        QtWidgets.QApplication.processEvents()
        if condition():
            return True
        if time.monotonic() > end:
            return False
        time.sleep(0.05)


PANEL = ("pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/"
         "scrollAreaWidgetContents/PropertiesFrame/ProxyPanel")


def output_messages():
    """The text of the Output Messages window."""
    QtWidgets = _qt()
    w = widget("pqClientMainWindow/outputWidgetDock/outputWidget")
    if w is None:
        return ""
    return "\n".join(t.toPlainText() for t in w.findChildren(QtWidgets.QTextEdit))


# ------------------------------------------------------------ the proxies
def find_proxy(xml_name):
    """The last pipeline proxy of that XML name (the one the test created)."""
    found = [p for p in simple.GetSources().values() if p.GetXMLName() == xml_name]
    return found[-1] if found else None


def info(proxy, port=0):
    return proxy.GetDataInformation(port)


def cell_range(proxy, name, port=0):
    a = info(proxy, port).GetCellDataInformation().GetArrayInformation(name)
    return a.GetComponentRange(0) if a is not None else None


def field_value(proxy, name, port=0):
    """A one-value field data array of the output (fetched only when the output has cells)."""
    a = info(proxy, port).GetFieldDataInformation().GetArrayInformation(name)
    return a.GetComponentRange(0)[0] if a is not None else None


def views_showing(proxy, port):
    """XML names of the views where that output port is visible."""
    names = []
    for view in simple.GetViews():
        rep = view.SMProxy.FindRepresentation(proxy.SMProxy, port)
        if rep is not None and servermanager._getPyProxy(rep).Visibility:
            names.append(view.GetXMLName())
    return names


def render_view():
    views = [v for v in simple.GetViews() if v.GetXMLName() == "RenderView"]
    return views[0] if views else None


# ------------------------------------------------------------ the panel
def _plugin_xml(xml_name):
    """The proxy's element in the plugin's XML files ($ODT_GUI_PLUGIN_XML)."""
    folder = os.environ["ODT_GUI_PLUGIN_XML"]
    for name in sorted(os.listdir(folder)):
        if name.endswith(".xml"):
            root = ET.parse(os.path.join(folder, name)).getroot()
            for element in root.iter("SourceProxy"):
                if element.get("name") == xml_name:
                    return element
    raise RuntimeError("no SourceProxy %r in %s" % (xml_name, folder))


def _decorators_allow(prop_element, proxy):
    """GenericDecorator visibility hints, evaluated as pqGenericPropertyWidgetDecorator does: on the
    property's unchecked value (what the panel shows before Apply), which is its value when unchanged."""
    hints = prop_element.find("Hints")
    if hints is None:
        return True
    for deco in hints.findall("PropertyWidgetDecorator"):
        if deco.get("type") != "GenericDecorator" or deco.get("mode") != "visibility":
            continue
        value = proxy.GetProperty(deco.get("property"))
        current = str(value[0] if hasattr(value, "__getitem__") and not isinstance(value, str) else value)
        wanted = deco.get("value")
        # An enumeration's property reads as its text in paraview.simple.
        prop = proxy.SMProxy.GetProperty(deco.get("property"))
        if prop.IsA("vtkSMIntVectorProperty"):
            current = str(prop.GetUncheckedElement(0))
        matches = current == wanted
        if deco.get("inverse") == "1":
            matches = not matches
        if not matches:
            return False
    return True


def expected_panel(xml_name, proxy, advanced):
    """{property name: group label} the panel should show, from the XML:
    every property except inputs and information-only ones, the advanced ones
    only in advanced mode, decorators applied; and the documentation of each."""
    element = _plugin_xml(xml_name)
    groups = {}
    for group in element.findall("PropertyGroup"):
        for p in group.findall("Property"):
            groups[p.get("name")] = group.get("label")
    shown, documented = {}, {}
    for child in element:
        if not child.tag.endswith("Property") or child.tag in ("InputProperty", "PropertyGroup"):
            continue
        if child.get("information_only") == "1" or child.get("panel_visibility") == "never":
            continue
        name = child.get("name")
        doc = child.find("Documentation")
        documented[name] = doc is not None and bool(" ".join((doc.text or "").split()))
        if child.get("panel_visibility") == "advanced" and not advanced:
            continue
        if not _decorators_allow(child, proxy):
            continue
        shown[name] = groups.get(name)
    return shown, documented


def panel_widgets():
    """(visible property widgets by name, visible group header texts) of the properties panel."""
    QtWidgets = _qt()
    panel = widget(PANEL)
    if panel is None:
        return None, None
    props, headers = {}, []
    for child in panel.children():
        if not isinstance(child, QtWidgets.QWidget) or not child.isVisibleTo(panel):
            continue
        if child.inherits("pqPropertyWidget"):
            props[child.objectName()] = child
            continue
        # A group header is pqProxyWidget::newGroupLabelWidget's container: a
        # plain QWidget holding a QLabel "<html><b>Group</b></html>" and a line.
        labels = [child] if isinstance(child, QtWidgets.QLabel) else \
            [w for w in child.children() if isinstance(w, QtWidgets.QLabel)]
        for label in labels:
            text = label.text()
            if text.startswith("<html><b>") and text.endswith("</b></html>"):
                headers.append(text[len("<html><b>"):-len("</b></html>")])
    return props, headers


@guarded
def panel(xml_name, advanced, tag=""):
    """The panel shows exactly the XML's properties for this mode, every one documented, under its group."""
    proxy = simple.GetActiveSource()
    check(proxy is not None and proxy.GetXMLName() == xml_name, "%s: the active source is a new %s"
          % (tag, xml_name), proxy.GetXMLName() if proxy is not None else None)
    if not wait_for(lambda: panel_widgets()[0], 20):
        check(False, "%s: the properties panel has property widgets" % tag)
        return
    props, headers = panel_widgets()
    shown, documented = expected_panel(xml_name, proxy, advanced)
    mode = "advanced" if advanced else "default"
    missing = sorted(set(shown) - set(props))
    extra = sorted(set(props) - set(shown))
    check(not missing and not extra, "%s (%s view): the panel shows the XML's %d properties, no more, no fewer"
          % (tag, mode, len(shown)), "missing %s, not expected %s" % (missing, extra))
    undocumented = sorted(n for n in props if not documented.get(n, False))
    check(not undocumented, "%s (%s view): every property shown has its <Documentation>" % (tag, mode),
          "undocumented: %s" % undocumented)
    wanted_groups = sorted(set(g for g in shown.values() if g))
    check(sorted(headers) == wanted_groups, "%s (%s view): the group headers are the XML groups with a "
          "property shown" % (tag, mode), "shown %s, expected %s" % (sorted(headers), wanted_groups))
    ungrouped = sorted(n for n, g in shown.items() if not g)
    check(not ungrouped, "%s (%s view): every property shown belongs to a group" % (tag, mode),
          "outside any group: %s" % ungrouped)
    _state.setdefault("panel_counts", {})[(xml_name, advanced, tag)] = len(props)


@guarded
def panel_mode_differs(xml_name):
    counts = _state.get("panel_counts", {})
    d = [n for (x, a, t), n in counts.items() if x == xml_name and not a]
    a = [n for (x, adv, t), n in counts.items() if x == xml_name and adv]
    check(d and a and max(a) > min(d), "%s: the advanced toggle shows more properties (%s -> %s)"
          % (xml_name, d, a))


# ------------------------------------------------------------ the mesher
@guarded
def mesher_applied(points, density_array="Density"):
    mesher = find_proxy("ODTMesher")
    if not check(mesher is not None, "an ODTMesher was created from the Filters menu"):
        return
    check(mesher.SMProxy.GetXMLLabel() == "ODT Mesher", "its label is 'ODT Mesher'", mesher.SMProxy.GetXMLLabel())
    density = mesher.Density
    # GetSources() is keyed by (name, id); a proxy property's [] takes no negative index.
    check(density is not None and density.GetXMLName() == "XMLImageDataReader"
          and any(name.startswith("cube_fig8_density") and proxy == density
                  for (name, _), proxy in simple.GetSources().items()),
          "its Density input is the .vti (Change Input)", density.GetXMLName() if density is not None else None)
    selection = list(mesher.DensityArray)
    check(bool(selection) and selection[len(selection) - 1] == density_array,
          "the panel set DensityArray to %r" % density_array, str(selection))
    check(mesher.NumberOfInteriorPoints == points, "the panel set NumberOfInteriorPoints to %d" % points,
          mesher.NumberOfInteriorPoints)
    mesh = info(mesher)
    check(mesh.GetNumberOfCells() > 0 and mesh.GetNumberOfPoints() >= points, "the mesh has cells and at "
          "least the %d interior points" % points, "%d cells, %d points" % (mesh.GetNumberOfCells(),
                                                                         mesh.GetNumberOfPoints()))
    rr = cell_range(mesher, "RadiusRatio")
    check(rr is not None and 0 < rr[0] <= rr[1] <= 1 + 1e-12, "RadiusRatio in (0, 1]", rr)
    vol = cell_range(mesher, "Volume")
    check(vol is not None and vol[0] > 0, "every tet has a positive volume", vol)
    rep = simple.GetDisplayProperties(mesher, render_view())
    check(rep.ColorArrayName[1] == "RadiusRatio", "the mesh is coloured by RadiusRatio (variable toolbar)",
          list(rep.ColorArrayName))
    check("RenderView" in views_showing(mesher, 0), "the Mesh port is shown in a render view",
          views_showing(mesher, 0))
    history_views(mesher, 200)


def history_views(proxy, max_rows):
    """Item 3: the Convergence History port opens in the plugin's ODT
    Convergence Chart (Plugin/ODTConvergenceChart.xml): Energy alone against
    the Iteration column, on a log left axis."""
    check("ODTConvergenceChartView" in views_showing(proxy, 1),
          "the Convergence History port opens in the ODT Convergence Chart", views_showing(proxy, 1))
    chart = [v for v in simple.GetViews() if v.GetXMLName() == "ODTConvergenceChartView"]
    if not chart:
        return
    rep = simple.GetDisplayProperties(simple.OutputPort(proxy, 1), chart[0])
    pairs = list(rep.SeriesVisibility)
    visible = [pairs[i] for i in range(0, len(pairs) - 1, 2) if pairs[i + 1] == "1"]
    check(visible == ["Energy"], "the chart draws Energy alone", visible)
    check(rep.UseIndexForXAxis == 0 and rep.XArrayName == "Iteration", "against the Iteration column",
          "UseIndexForXAxis %s, XArrayName %s" % (rep.UseIndexForXAxis, rep.XArrayName))
    check(chart[0].LeftAxisLogScale == 1, "on a log left axis", chart[0].LeftAxisLogScale)
    rows = info(proxy, 1).GetNumberOfRows()
    check(0 < rows <= max_rows + 1000, "the history has rows", rows)
    _state["chart"] = {"visible": visible, "x": rep.XArrayName, "use_index": rep.UseIndexForXAxis,
                       "log": chart[0].LeftAxisLogScale}


@guarded
def frame_mesh(active="RenderView"):
    """Puts the render view's camera at a fixed position and makes it the active
    view (the one the baseline is compared with); hides the chart's view from
    the comparison by activating the render view."""
    view = render_view()
    simple.SetActiveView(view)
    # Only the meshes in the picture: the Boundary port lies on the mesh's
    # faces, and two coincident surfaces z-fight, pixel by pixel at random.
    for proxy in simple.GetSources().values():
        for port in range(1, proxy.GetNumberOfOutputPorts()):
            rep = servermanager.GetRepresentation(simple.OutputPort(proxy, port), view)  # None if absent
            if rep is not None:
                rep.Visibility = 0
    view.CameraPosition = [4.0, 3.0, 5.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera()
    view.OrientationAxesVisibility = 0
    simple.Render(view)
    check(simple.GetActiveView() == view, "the render view is the active view for the image comparison")


# ------------------------------------------------------------ abort
@guarded
def arm_abort(xml_name, after_seconds=2.0):
    """Presses abort once the run has shown progress for `after_seconds`.

    ParaView >= 5.12 enables the status bar's abort button while a filter
    runs, and its press sets the algorithm's AbortExecute. ParaView 5.11
    never enables it (pqProgressManager::setEnableAbort has no caller and
    its abort() signal no receiver), and Qt processes no events while a
    builtin-session filter runs, so no XML event can press it mid-run. The
    observer, called on the filter's progress events in the GUI process,
    presses the button when it is enabled and otherwise does what the
    button's press does in 5.12: SetAbortExecute(1) on the filter."""
    proxy = simple.GetActiveSource()
    if not check(proxy is not None and proxy.GetXMLName() == xml_name, "the %s to abort is active" % xml_name):
        return
    algorithm = proxy.GetClientSideObject()
    button = widget("pqClientMainWindow/statusbar")
    QtWidgets = _qt()
    abort_button = None
    if button is not None:
        found = [b for b in button.findChildren(QtWidgets.QToolButton) if b.objectName() == "AbortButton"]
        abort_button = found[0] if found else None
    state = {"first": None, "aborted_at": None, "progress": None, "button_enabled": None, "events": 0}
    _state["abort"] = state

    def on_progress(obj, event):
        now = time.monotonic()
        state["events"] += 1
        if state["first"] is None:
            state["first"] = now
        if state["aborted_at"] is None and now - state["first"] >= after_seconds:
            state["aborted_at"] = now
            state["progress"] = obj.GetProgress()
            state["button_enabled"] = bool(abort_button is not None and abort_button.isEnabled())
            if state["button_enabled"]:
                abort_button.pressed.emit()
            else:
                obj.SetAbortExecute(1)
    from vtkmodules.vtkCommonCore import vtkCommand
    state["tag"] = algorithm.AddObserver(vtkCommand.ProgressEvent, on_progress)
    state["algorithm"] = algorithm
    check(abort_button is not None, "the status bar has its AbortButton")


@guarded
def aborted(xml_name, max_seconds_after_abort):
    state = _state.get("abort", {})
    end = time.monotonic()
    proxy = find_proxy(xml_name)
    algorithm = state.get("algorithm")
    if algorithm is not None:
        algorithm.RemoveObserver(state["tag"])
    if not check(state.get("aborted_at") is not None, "the run reported progress and was aborted",
                 "%d progress events" % state.get("events", 0)):
        return
    check(True, "abort pressed at progress %.3f; ParaView's abort button was %s" % (
        state["progress"], "enabled (pressed)" if state["button_enabled"] else
        "disabled, as in every ParaView 5.11 run (AbortExecute set as 5.12's button does)"))
    took = end - state["aborted_at"]
    check(took < max_seconds_after_abort, "the filter returned within %g s of the abort" % max_seconds_after_abort,
          "%.1f s" % took)
    # Responsive: the event loop runs again (a zero-delay timer fires).
    from PyQt5 import QtCore
    fired = []
    QtCore.QTimer.singleShot(0, lambda: fired.append(1))
    check(wait_for(lambda: fired, 10), "the GUI's event loop runs after the abort")
    mesh = info(proxy)
    cells = mesh.GetNumberOfCells()
    if cells == 0:
        check(True, "the output is empty after the abort")
        check("Aborted" in output_messages(), "Output Messages says the run was aborted",
              output_messages()[-300:])
    else:
        vol = cell_range(proxy, "Volume")
        rr = cell_range(proxy, "RadiusRatio")
        check(vol is not None and vol[0] > 0 and rr is not None and 0 < rr[0] <= rr[1] <= 1 + 1e-12,
              "the output after the abort is a valid mesh (%d cells): volumes > 0, RadiusRatio in (0, 1]" % cells,
              "Volume %s, RadiusRatio %s" % (vol, rr))


@guarded
def runs_after_abort(xml_name, points):
    proxy = find_proxy(xml_name)
    mesh = info(proxy)
    check(mesh.GetNumberOfCells() > 0 and proxy.NumberOfInteriorPoints == points,
          "a second Apply (%d points) after the abort runs to a mesh" % points,
          "%d cells" % mesh.GetNumberOfCells())
    vol = cell_range(proxy, "Volume")
    check(vol is not None and vol[0] > 0, "its volumes are positive", vol)


# ------------------------------------------------------------ errors
@guarded
def refused(xml_name, phrase):
    """The filter refused its input: the error in Output Messages, an empty
    output, ParaView alive (this check runs in it, after the error)."""
    proxy = find_proxy(xml_name)
    if not check(proxy is not None, "the %s exists" % xml_name):
        return
    dock = widget("pqClientMainWindow/outputWidgetDock")
    check(wait_for(lambda: dock is not None and dock.isVisible(), 20), "the Output Messages window opened")
    check(wait_for(lambda: phrase in output_messages(), 20), "Output Messages has the error %r" % phrase,
          output_messages()[-400:])
    check("vtkODT" in output_messages(), "... from the plugin's filter", output_messages()[-200:])
    check(info(proxy).GetNumberOfCells() == 0, "the output is empty", info(proxy).GetNumberOfCells())
    _state["messages_checked"] = True


@guarded
def alive_after_errors():
    sphere = find_proxy("SphereSource")
    if sphere is not None:
        wait_for(lambda: "RenderView" in views_showing(sphere, 0), 10)
    detail = "no SphereSource proxy (sources: %s)" % sorted(p.GetXMLName() for p in simple.GetSources().values()) \
        if sphere is None else "%d cells, shown in %s; views %s, active %s" % (info(sphere).GetNumberOfCells(), views_showing(sphere, 0),
                                                 [v.GetXMLName() for v in simple.GetViews()],
                                                 simple.GetActiveView().GetXMLName() if simple.GetActiveView() else None)
    check(sphere is not None and info(sphere).GetNumberOfCells() > 0 and
          "RenderView" in views_showing(sphere, 0), "after the errors ParaView makes and shows a Sphere source", detail)


@guarded
def optimizer_applied():
    opt = find_proxy("ODTMeshOptimizer")
    if not check(opt is not None, "an ODTMeshOptimizer was created from the Filters menu"):
        return
    check(opt.SMProxy.GetXMLLabel() == "ODT Mesh Optimizer", "its label is 'ODT Mesh Optimizer'")
    src = opt.Input
    n_in = info(src).GetNumberOfCells()
    mesh = info(opt)
    check(mesh.GetNumberOfCells() > 0, "the optimised mesh has cells", "%d (TetGen's: %d)" %
          (mesh.GetNumberOfCells(), n_in))
    vol = cell_range(opt, "Volume")
    check(vol is not None and vol[0] > 0, "every tet has a positive volume", vol)
    before = field_value(opt, "InputMeanRadiusRatio")
    after = field_value(opt, "MeanRadiusRatio")
    check(before is not None and after is not None and after > before, "the mean radius ratio went up",
          "%s -> %s" % (before, after))
    rep = simple.GetDisplayProperties(opt, render_view())
    check(rep.ColorArrayName[1] == "RadiusRatio", "the mesh is coloured by RadiusRatio", list(rep.ColorArrayName))
    history_views(opt, 200)


@guarded
def save_screenshots(folder):
    """The README's pictures (gui_test.py --docs-images): the whole window
    (gui_odt_mesher.png), then the mesh's RadiusRatio histogram in a Bar
    Chart View (gui_quality_histogram.png). Only with --docs-images: the
    histogram's view would otherwise change the view the baseline compares."""
    if not folder:
        return
    os.makedirs(folder, exist_ok=True)
    main = widget("pqClientMainWindow")
    main.grab().save(os.path.join(folder, "gui_odt_mesher.png"))
    check(True, "saved the window to %s" % folder)
    # The histogram is of a mesh at the filter's defaults (the test's own
    # run is a quick one: 300 points, no quality improvement).
    surfaces = [p for p in simple.GetSources().values() if p.GetXMLName() == "XMLPolyDataReader"]
    if not surfaces:
        return
    mesher = simple.ODTMesher(Input=surfaces[0])
    histogram = simple.Histogram(Input=mesher)
    histogram.SelectInputArray = ["CELLS", "RadiusRatio"]
    histogram.BinCount = 50
    histogram.CustomBinRanges = [0.0, 1.0]
    histogram.UseCustomBinRanges = 1
    view = simple.CreateView("XYBarChartView")
    # A view of its own tab: a view in no layout renders garbage in the GUI.
    simple.AssignViewToLayout(view=view, layout=simple.CreateLayout("RadiusRatio histogram"), hint=0)
    view.ChartTitle = "ODT Mesher at its defaults, Data/cube.vtp: RadiusRatio"
    view.BottomAxisTitle = "RadiusRatio"
    view.LeftAxisTitle = "Tetrahedra"
    view.ShowLegend = 0
    display = simple.Show(histogram, view)
    display.SeriesColor = ["bin_values", "0.23", "0.30", "0.75"]
    simple.Render(view)
    simple.SaveScreenshot(os.path.join(folder, "gui_quality_histogram.png"), view, ImageResolution=[800, 450],
                          FontScaling="Do not scale fonts")
    check(True, "saved the RadiusRatio histogram of a default mesh to %s" % folder)


def done():
    check(True, "done")


def dump_widgets(path, root="pqClientMainWindow"):
    """Writes every object path under `root` with its class and visibility
    (to find the names an XML event needs when re-recording by hand)."""
    QtWidgets = _qt()
    with open(path, "w") as f:
        def walk(obj, prefix):
            name = obj.objectName()
            p = prefix + "/" + name if prefix else name
            visible = obj.isVisible() if isinstance(obj, QtWidgets.QWidget) else ""
            f.write("%s [%s] %s\n" % (p, obj.metaObject().className(), visible))
            for c in obj.children():
                walk(c, p)
        walk(widget(root), "")
