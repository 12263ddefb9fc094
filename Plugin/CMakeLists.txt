paraview_add_plugin(ODTMesh
  VERSION "${PROJECT_VERSION}"
  # Built and installed by the top-level vtk_module_build: the plugin only
  # wraps them for the server manager.
  MODULES ODT::FiltersODT ODT::IOODT
  SERVER_MANAGER_XML
    ODTConvergenceChart.xml
    ODTMesher.xml
    ODTMeshOptimizer.xml
    ODTSizingField.xml
    ODTSurfaceRemesher.xml
    ODTSurfaceRepair.xml)
