set(classes
  vtkODTMesher
  vtkODTSizingField)

vtk_module_add_module(ODT::FiltersODT
  CLASSES ${classes})
vtk_module_link(ODT::FiltersODT PRIVATE odtcore)
