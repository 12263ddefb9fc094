<?xml version="1.0" ?>
<!-- gui.broken_surface: an open surface (cube_coarse without two triangles)
     meshed from the GUI with Surface Repair Off (the default, Auto, would
     repair it: issue 26), and a tetrahedral mesh with an inverted tet given
     to the ODT Mesh Optimizer: each error must open the Output Messages
     window with the filter's message, the output be empty, and ParaView go
     on (a Sphere source is made and shown afterwards). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="@TMP@/open_cube.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Mesh Generation" command="activate" arguments="ODTMesher" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import paraview.simple as ps; ps.GetActiveSource().SurfaceRepair = 'Off'" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/NumberOfInteriorPoints/LineEdit0" command="set_string" arguments="200" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/outputWidgetDock" property="visible" arguments="true" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import gui_checks as g; g.refused('ODTMesher', 'open surface')" />
  <pqevent object="pqClientMainWindow/outputWidgetDock/qt_dockwidget_closebutton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="@TMP@/inverted_tet.vtu" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Mesh Generation" command="activate" arguments="ODTMeshOptimizer" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/outputWidgetDock" property="visible" arguments="true" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="g.refused('ODTMeshOptimizer', 'positive volume')" />
  <!-- The optimizer's history chart opened beside the render view and is active (as Plot Over Line's does): the user clicks the render view (Frame.1) first. -->
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.1/TitleBar/TitleLabel" command="mousePress" arguments="1,1,0,32,7" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.1/TitleBar/TitleLabel" command="mouseRelease" arguments="1,0,0,32,7" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SphereSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="g.alive_after_errors(); g.done()" />
</pqevents>
