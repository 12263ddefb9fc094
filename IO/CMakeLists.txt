vtk_module_add_module(ODT::IOODT
  CLASSES vtkODTMeshWriter)
# The core's file formats and safe writing (IO) and the boundary faces of a
# tet mesh (Mesh).
vtk_module_link(ODT::IOODT PRIVATE odt_io odt_mesh)
