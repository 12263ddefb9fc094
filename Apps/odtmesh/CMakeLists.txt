add_executable(odtmesh odtmesh.cxx odtmeshOptions.cxx odtmeshReaders.cxx odtPLYCheck.cxx)
# odtmesh --version: the project's version, from project() in the top CMakeLists.txt.
target_compile_definitions(odtmesh PRIVATE ODTMESH_VERSION="${PROJECT_VERSION}")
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
