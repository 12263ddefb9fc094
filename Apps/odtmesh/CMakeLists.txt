add_executable(odtmesh odtmesh.cxx odtmeshOptions.cxx odtmeshReaders.cxx odtPLYCheck.cxx)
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
# Installed next to the libraries: bin/odtmesh finds lib/ through its RPATH.
set_target_properties(odtmesh PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS odtmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
