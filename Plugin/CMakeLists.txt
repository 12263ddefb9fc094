paraview_add_plugin(ODTMesh
  VERSION "${PROJECT_VERSION}"
  MODULES ODT::FiltersODT
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    ODTMesher.xml
    ODTMeshOptimizer.xml
    ODTSizingField.xml
    ODTSurfaceRemesher.xml)
