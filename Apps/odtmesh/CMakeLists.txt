add_executable(odtmesh odtmesh.cxx odtmeshOptions.cxx odtPLYCheck.cxx)
target_link_libraries(odtmesh PRIVATE
  ODT::FiltersODT
  odtcore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::IOCore
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML)
