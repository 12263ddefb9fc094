# The P1 finite-element Poisson solver and the structured cube meshes used to
# reproduce the paper's evaluation (section 5.4, Table 1). Plain C++17 and
# Eigen, no VTK: odtcore only provides the mesh types (odtTypes.h), Eigen, and
# for the tests odtQuality and odtRandom.
add_library(odtfem STATIC
  odtPoisson.cxx
  odtStructuredCube.cxx)
set_target_properties(odtfem PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(odtfem PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(odtfem PUBLIC odtcore)
target_compile_options(odtfem PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

set(fem_tests
  TestPoissonLinear
  TestPoissonConvergence)
foreach (test IN LISTS fem_tests)
  add_executable(${test} ${test}.cxx)
  target_include_directories(${test} PRIVATE "${PROJECT_SOURCE_DIR}/Testing")
  target_link_libraries(${test} PRIVATE odtfem)
  target_compile_options(${test} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  add_test(NAME fem.${test} COMMAND ${test})
endforeach ()

odt_default_test_timeouts()
