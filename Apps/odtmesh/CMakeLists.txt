add_executable(odtmesh odtmesh.cxx)
target_link_libraries(odtmesh PRIVATE
  ODT::FiltersODT
  ODT::IOODT
  odtcore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::IOCore
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML)
