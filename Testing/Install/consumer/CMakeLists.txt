# SPDX-License-Identifier: BSD-3-Clause
# A program outside the project that uses the installed ODT Mesher package:
# what a user's CMakeLists.txt looks like (see README "C++").
cmake_minimum_required(VERSION 3.16)
project(ODTConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(ODTMesh REQUIRED)

add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE ODT::FiltersODT ODT::IOODT VTK::IOGeometry)
# VTK's object factories (none in these modules today, but the pattern every
# VTK program needs).
vtk_module_autoinit(TARGETS consumer MODULES ODT::FiltersODT ODT::IOODT VTK::IOGeometry)
