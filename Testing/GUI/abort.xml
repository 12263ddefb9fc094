<?xml version="1.0" ?>
<!-- gui.abort: a long ODT Mesher run (30000 interior points, minutes here)
     and a ODT Mesh Optimizer run, each aborted 2 s into its progress
     (gui_checks.arm_abort: ParaView 5.11's abort button is never enabled,
     see there); the filter must return soon, the GUI's event loop run, the
     output be empty (with "Aborted" in Output Messages) or a valid mesh; a
     second Apply must then run to a mesh. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/cube_coarse.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Mesh Generation" command="activate" arguments="ODTMesher" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/NumberOfInteriorPoints/LineEdit0" command="set_string" arguments="30000" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import gui_checks as g; g.arm_abort('ODTMesher', 2.0)" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="g.aborted('ODTMesher', 30.0)" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/NumberOfInteriorPoints/LineEdit0" command="set_string" arguments="200" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Optimizer/ComboBox" command="set_string" arguments="LBFGS" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="g.runs_after_abort('ODTMesher', 200); g.done()" />
</pqevents>
