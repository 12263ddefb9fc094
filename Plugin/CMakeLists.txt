paraview_add_plugin(ODTMesh
  VERSION "${PROJECT_VERSION}"
  MODULES ODT::FiltersODT ODT::IOODT
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../IO/vtk.module"
  SERVER_MANAGER_XML
    ODTMesher.xml
    ODTSizingField.xml
    ODTSurfaceRemesher.xml)
