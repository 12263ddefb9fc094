set(classes
  vtkODTMesher
  vtkODTSizingField
  vtkODTSurfaceRemesher)

vtk_module_add_module(ODT::FiltersODT
  CLASSES ${classes}
  SOURCES odtBoundaryOutput.cxx odtVTKAdaptors.cxx
  PRIVATE_HEADERS odtBoundaryOutput.h odtVTKAdaptors.h)
vtk_module_link(ODT::FiltersODT PRIVATE odtcore)
