<?xml version="1.0" ?>
<!-- gui.optimizer: TetGen's -pq1.414 mesh of Data/cube_coarse.vtp (made by
     gui_test.py with the tetgen program) opened from the toolbar, "ODT Mesh
     Optimizer" from Filters > Mesh Generation, LBFGS and 20 iterations typed
     in the panel, Apply, coloured by RadiusRatio; gui_checks checks quality
     up, volumes and the history chart; the render view is compared with
     Testing/Data/Baseline/gui_optimizer.png. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="@TMP@/cube_tetgen.vtu" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Mesh Generation" command="activate" arguments="ODTMeshOptimizer" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Optimizer/ComboBox" command="set_string" arguments="LBFGS" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/MaxIterations/LineEdit0" command="set_string" arguments="20" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- The history chart opened beside the render view and is active: a click on its title makes the render view (Frame.1) active. -->
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.1/TitleBar/TitleLabel" command="mousePress" arguments="1,1,0,32,7" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.1/TitleBar/TitleLabel" command="mouseRelease" arguments="1,0,0,32,7" />
  <pqevent object="pqClientMainWindow/variableToolbar/displayColor/Variables" command="set_string" arguments="RadiusRatio" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="import gui_checks as g; g.optimizer_applied(); g.frame_mesh(); g.done()" />
</pqevents>
