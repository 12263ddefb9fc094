# The mesh-generation core: no VTK types. Static and position independent,
# linked into the VTK module and into the core tests.
add_library(odtcore STATIC
  odtBoundaryGuard.cxx
  odtEnergy.cxx
  odtLBFGS.cxx
  odtMesher.cxx
  odtQuality.cxx
  odtSampler.cxx
  odtSizingField.cxx
  odtSliverPerturbation.cxx
  odtSurfaceCheck.cxx
  odtSurfaceRemesher.cxx
  odtTetGenTerminate.cxx
  odtTriangulator.cxx
  odtTypes.cxx)
set_target_properties(odtcore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(odtcore
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${TETGEN_INCLUDE_DIR}")
target_include_directories(odtcore SYSTEM PUBLIC "${LBFGSPP_INCLUDE_DIR}")
target_link_libraries(odtcore PUBLIC Eigen3::Eigen PRIVATE "${TETGEN_LIBRARY}")
target_compile_options(odtcore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
