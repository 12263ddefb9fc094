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

# Layer 2 and 3: the VTK module (Filters/) built through the ParaView plugin
# (Plugin/), so the same module serves ParaView, pvpython and C++ programs.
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
