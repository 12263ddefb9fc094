set(classes
  vtkODTMesher
  vtkODTMeshOptimizer
  vtkODTSizingField
  vtkODTSurfaceRemesher)

vtk_module_add_module(ODT::FiltersODT
  CLASSES ${classes}
  SOURCES odtBoundaryOutput.cxx odtParallel.cxx odtVTKAdaptors.cxx
  PRIVATE_HEADERS odtBoundaryOutput.h odtParallel.h odtStageProperties.h odtVTKAdaptors.h)
# The core layers the filters call (Volume: the mesher, the optimiser and the
# remesher's pipeline; Sizing: the sizing field); the lower ones come with them.
vtk_module_link(ODT::FiltersODT PRIVATE odt_volume odt_sizing)
