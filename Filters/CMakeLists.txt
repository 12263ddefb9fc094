set(classes
  vtkODTMesher
  vtkODTMeshOptimizer
  vtkODTSizingField
  vtkODTSurfaceRemesher)

vtk_module_add_module(ODT::FiltersODT
  CLASSES ${classes}
  SOURCES odtVTKAdaptors.cxx
  PRIVATE_HEADERS odtStageProperties.h odtVTKAdaptors.h)
vtk_module_link(ODT::FiltersODT PRIVATE odtcore)
