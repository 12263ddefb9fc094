# Tier 1: the core alone, without VTK.
set(core_tests
  TestGlobalODT
  TestImproveKernels
  TestImproveMesh
  TestIncrementalTriangulator
  TestLocalODT
  TestMeshFiles
  TestMeshFormats
  TestNestedDomains
  TestOptimizeMesh
  TestRepairSurface
  TestShapeSizing
  TestSizingField
  TestODTEnergy
  TestSurfaceCheck
  TestSurfaceRemesher
  TestTetGenIsolation
  TestTetrahedralization
  TestThreads
  TestTriangulator)
foreach (test IN LISTS core_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE odtcore)
  target_include_directories(${test} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/Testing")
  add_test(NAME core.${test} COMMAND ${test})
endforeach ()
# The longest core tests start first (see Testing/Cxx/CMakeLists.txt).
set_tests_properties(core.TestImproveMesh PROPERTIES COST 60)
set_tests_properties(core.TestOptimizeMesh core.TestNestedDomains PROPERTIES COST 45)

odt_default_test_timeouts()
