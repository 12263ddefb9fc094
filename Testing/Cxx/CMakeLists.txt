# Tier 2: the VTK filters, on the shapes of Data/.
set(vtk_tests
  TestODTMesherBadInput
  TestODTMesherBoundary
  TestODTMesherDefaults
  TestODTMesherDensityGradation
  TestODTMesherGlobal
  TestODTMesherGradation
  TestODTMesherImprovement
  TestODTMesherProgress
  TestODTMesherRegions
  TestODTMesherSizes
  TestODTMesherSlivers
  TestODTMesherThinParts
  TestODTMesherValidity
  TestODTMeshOptimizer
  TestODTRobustness
  TestODTSizingField
  TestODTSurfaceRemesher
  TestODTSurfaceRepair)
# Each test is its own executable as vtk_module_test_executable makes one:
# linked to ODT::FiltersODT and the TEST_DEPENDS of Filters/vtk.module, with
# vtk_module_autoinit (_vtk_build_test names the module under test, as
# vtk_module_build sets it for a module's Testing/ folder). Not
# vtk_add_test_cxx: it names a test "<module>Cxx-<name>" and runs it through
# a shared test driver with "-D <data> -T <tmp> -V <baseline>" flags, where
# these tests are vtk.<name> (scripts select -R '^(core|vtk)\.') with the
# Data/ folder as their one argument.
set(_vtk_build_test ODT::FiltersODT)
foreach (test IN LISTS vtk_tests)
  vtk_module_test_executable(${test} ${test}.cxx)
  # The core's checks and shapes (odtSurfaceCheck.h, odtTetGenCall.h, ...).
  target_link_libraries(${test} PRIVATE odtcore)
  # The core tests' shapes (odtTestShapes.h) for surfaces built in code.
  target_include_directories(${test} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core" "${PROJECT_SOURCE_DIR}/Testing")
  add_test(NAME vtk.${test} COMMAND ${test} "${PROJECT_SOURCE_DIR}/Data")
endforeach ()

# The writer (ODT::IOODT), the same way: linked to the TEST_DEPENDS of
# IO/vtk.module, and to the core's readers (odt_io: odtMeshFiles.h) that read
# its Gmsh and Medit files back.
set(_vtk_build_test ODT::IOODT)
vtk_module_test_executable(TestODTMeshWriter TestODTMeshWriter.cxx)
target_link_libraries(TestODTMeshWriter PRIVATE odt_io)
add_test(NAME vtk.TestODTMeshWriter COMMAND TestODTMeshWriter "${PROJECT_SOURCE_DIR}/Data")

# The longest tests start first (ctest runs a higher COST earlier; a fresh
# clone has no timings of its own): with -j2 they no longer end the run
# alone. Their seconds under the sanitizers (scripts/check-sanitizers.sh, a
# fresh clone, 2026-12-25).
set_tests_properties(vtk.TestODTSurfaceRepair PROPERTIES COST 350)
set_tests_properties(vtk.TestODTMesherThinParts PROPERTIES COST 210)
set_tests_properties(vtk.TestODTMesherRegions PROPERTIES COST 160)
set_tests_properties(vtk.TestODTSurfaceRemesher PROPERTIES COST 110)
set_tests_properties(vtk.TestODTMesherGradation PROPERTIES COST 100)
set_tests_properties(vtk.TestODTRobustness PROPERTIES COST 60)
unset(_vtk_build_test)

odt_default_test_timeouts()
