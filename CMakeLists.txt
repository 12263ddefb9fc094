cmake_minimum_required(VERSION 3.16)
# C as well as CXX: ParaView's FindHDF5 runs a C try-compile.
project(ODTMesh VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)

find_package(ParaView 5.10 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h REQUIRED)

option(ODT_BUILD_TESTING "Build the tests" ON)
if (ODT_BUILD_TESTING)
  enable_testing()
endif ()

# Layer 1: the mesh-generation core, plain C++ (Eigen, TetGen, LBFGS++).
add_subdirectory(Filters/Core)

# Layer 2: the VTK modules, the filters (Filters/) and the file formats
# (IO/), built and installed as a CMake package: the library in lib/, the
# headers in include/odtmesh/, ODTMeshConfig.cmake in lib/cmake/ODTMesh/, so
# that find_package(ODTMesh) + target_link_libraries(app ODT::FiltersODT)
# works (Testing/Install). The same libraries serve ParaView (the plugin
# below), pvpython and Python (the wrapping below) and C++ programs.
set(odt_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/ODTMesh")
vtk_module_scan(
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/IO/vtk.module"
  REQUEST_MODULES ODT::FiltersODT ODT::IOODT
  PROVIDES_MODULES odt_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES ${odt_modules}
  PACKAGE ODTMesh
  INSTALL_EXPORT ODTMesh
  VERSION "${PROJECT_VERSION}"
  SOVERSION "${PROJECT_VERSION_MAJOR}"
  ENABLE_WRAPPING ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/odtmesh"
  CMAKE_DESTINATION "${odt_cmake_destination}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/ODTMesh")

include(CMakePackageConfigHelpers)
configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/ODTMeshConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${odt_cmake_destination}/ODTMeshConfig.cmake"
  INSTALL_DESTINATION "${odt_cmake_destination}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${odt_cmake_destination}/ODTMeshConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/${odt_cmake_destination}/ODTMeshConfig.cmake"
    "${CMAKE_BINARY_DIR}/${odt_cmake_destination}/ODTMeshConfigVersion.cmake"
  DESTINATION "${odt_cmake_destination}")
install(FILES LICENSE LICENSES/AGPL-3.0-or-later.txt
  DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/ODTMesh")

# The same modules for Python: the package `odtmesh` (vtk_module_wrap_python,
# over ParaView's vtkmodules), importable in pvpython, pvbatch and Debian's
# python3 without the plugin. Installed where Debian's python3 looks:
# lib/python3/dist-packages under /usr, lib/python3.X/dist-packages elsewhere
# (/usr/local/lib/python3.11/dist-packages is on its path).
option(ODT_WRAP_PYTHON "Build the Python package odtmesh" ON)
if (ODT_WRAP_PYTHON)
  find_package(Python3 3.6 REQUIRED COMPONENTS Interpreter Development.Module)
  if (CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(odt_python_default "lib/python3/dist-packages")
  else ()
    set(odt_python_default "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
  endif ()
  set(ODT_PYTHON_DESTINATION "${odt_python_default}" CACHE STRING
    "Where the Python package odtmesh goes, relative to the install prefix")
  vtk_module_wrap_python(
    MODULES ${odt_modules}
    TARGET ODTMesh::Python
    PYTHON_PACKAGE odtmesh
    MODULE_DESTINATION "${ODT_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION "${odt_cmake_destination}"
    INSTALL_EXPORT ODTMeshPython
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/__init__.py"
    "${CMAKE_BINARY_DIR}/${ODT_PYTHON_DESTINATION}/odtmesh/__init__.py" COPYONLY)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/__init__.py"
    DESTINATION "${ODT_PYTHON_DESTINATION}/odtmesh")
endif ()

# Layer 3: the ParaView plugin (Plugin/: XML only) over those modules, in
# lib/paraview-plugins/ODTMesh/ (PV_PLUGIN_PATH), finding the libraries in
# lib/ through its RPATH.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS odt_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS ${odt_plugins}
  AUTOLOAD ${odt_plugins})

# The command-line program.
add_subdirectory(Apps/odtmesh)

if (ODT_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
