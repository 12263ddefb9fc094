vtk_module_add_module(ODT::IOODT
  CLASSES vtkODTMeshWriter)
vtk_module_link(ODT::IOODT PRIVATE odtcore)
