# Benchmarks: built with the project, run by hand (never timed in ctest).
# They link the VTK module for the filters' density adaptor
# (odtBenchmarkUtilities.h: MakeGridDensity, odtVTKAdaptors.h).
add_executable(odt_benchmark odt_benchmark.cxx)
target_link_libraries(odt_benchmark PRIVATE
  ODT::FiltersODT
  odtcore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  VTK::ImagingCore)
target_compile_definitions(odt_benchmark PRIVATE "ODT_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
target_include_directories(odt_benchmark PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core" "${PROJECT_SOURCE_DIR}/Testing")

# The paper's Table 1 (section 5.4) and its graded counterpart, in one run:
# structured, TetGen (volume bound tuned to the vertex count), our optimisers
# and Gmsh when installed, with the FEM errors of odtfem. TetGen is linked
# directly because the TetGen rows call its own quality mesher.
add_executable(odt_table1 table1.cxx)
target_include_directories(odt_table1 PRIVATE "${TETGEN_INCLUDE_DIR}")
target_link_libraries(odt_table1 PRIVATE
  ODT::FiltersODT
  odtcore
  odtfem
  "${TETGEN_LIBRARY}"
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  VTK::ImagingCore)
target_compile_definitions(odt_table1 PRIVATE "ODT_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
target_compile_options(odt_table1 PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
# The reduced table, so the program cannot rot: it exits non-zero when a row
# fails to produce a mesh or a finite error. Timings are not checked.
add_test(NAME bench.table1_reduced COMMAND odt_table1 --vertices 400 --rounds 2)
set_tests_properties(bench.table1_reduced PROPERTIES TIMEOUT 300)

# The paper's Table 2 (running times: initialisation, global ODT, sliver
# perturbation) on Data/'s cube, L-shape and torus, or on given surfaces.
add_executable(odt_table2 table2.cxx)
target_link_libraries(odt_table2 PRIVATE
  ODT::FiltersODT
  odtcore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML)
target_compile_definitions(odt_table2 PRIVATE "ODT_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
target_include_directories(odt_table2 PRIVATE "${PROJECT_SOURCE_DIR}/Testing")
target_compile_options(odt_table2 PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# The boundary remesher: time, memory, triangle angles before/after, and the
# slivers of the tet meshes of the raw and the remeshed surface.
add_executable(odt_remesh_benchmark odt_remesh_benchmark.cxx)
target_link_libraries(odt_remesh_benchmark PRIVATE
  ODT::FiltersODT
  odtcore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  VTK::ImagingCore)
# The automatic sizing field (odtSizingField.h): time per stage on one
# surface and grid, peak memory, and one TetGen Delaunay of the same samples
# as the peer cost. Run by hand; the reduced run below only checks it works.
add_executable(odt_sizing_benchmark odt_sizing_benchmark.cxx)
target_link_libraries(odt_sizing_benchmark PRIVATE
  ODT::FiltersODT
  odtcore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::FiltersModeling
  VTK::IOXML
  VTK::ImagingCore)
target_compile_options(odt_sizing_benchmark PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
add_test(NAME bench.sizing_reduced
  COMMAND odt_sizing_benchmark "${PROJECT_SOURCE_DIR}/Data/thin_thick.vtp" --dimensions 32)

# The TetGen guard's cost (odtTetGenCall.h): one CDT in-process and in a
# forked child, with the host holding up to 2 GB. Run by hand; the reduced
# run only checks it works.
add_executable(odt_tetgen_isolation_benchmark odt_tetgen_isolation_benchmark.cxx)
target_link_libraries(odt_tetgen_isolation_benchmark PRIVATE odtcore)
target_compile_options(odt_tetgen_isolation_benchmark PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
add_test(NAME bench.tetgen_isolation_reduced
  COMMAND odt_tetgen_isolation_benchmark --points 0,1000 --ballast 0 --repeat 1)

# The mesh-improvement stage after global ODT + sliver perturbation (issue
# 13's figures: dihedral range, radius ratio, tets outside the target, the
# Poisson errors, the stage's time and share). Run by hand.
add_executable(odt_improve_benchmark odt_improve_benchmark.cxx)
target_link_libraries(odt_improve_benchmark PRIVATE
  ODT::FiltersODT
  odtcore
  odtfem
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  VTK::ImagingCore)
target_compile_definitions(odt_improve_benchmark PRIVATE "ODT_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
target_compile_options(odt_improve_benchmark PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# The mesh optimiser (issue 16's figures): TetGen, Gmsh (when installed) and
# this project's meshes of the Data/ shapes and a scan, before and after
# odt::OptimizeMesh, with the Poisson errors on the cube. Run by hand.
add_executable(odt_optimize_benchmark odt_optimize_benchmark.cxx)
target_link_libraries(odt_optimize_benchmark PRIVATE
  ODT::FiltersODT
  odtcore
  odtfem
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  VTK::ImagingCore)
target_compile_definitions(odt_optimize_benchmark PRIVATE "ODT_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
target_compile_options(odt_optimize_benchmark PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

odt_default_test_timeouts()
