set(classes
  vtkODTMesher
  vtkODTMeshOptimizer
  vtkODTSizingField
  vtkODTSurfaceRemesher
  vtkODTSurfaceRepair)

vtk_module_add_module(ODT::FiltersODT
  CLASSES ${classes}
  SOURCES odtBoundaryOutput.cxx odtParallel.cxx odtVTKAdaptors.cxx
  PRIVATE_HEADERS odtBoundaryOutput.h odtParallel.h odtStageProperties.h odtVTKAdaptors.h)
vtk_module_link(ODT::FiltersODT PRIVATE odtcore)
