cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's CMake package (its FindHDF5) needs both.
project(app LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ODTMesh REQUIRED)
add_executable(app app.cxx)
target_link_libraries(app PRIVATE ODT::FiltersODT ODT::IOODT VTK::IOGeometry)
vtk_module_autoinit(TARGETS app MODULES ODT::FiltersODT ODT::IOODT VTK::IOGeometry)
