# Tier 2: the VTK filters, on the shapes of Data/.
set(vtk_tests
  TestODTMesherBadInput
  TestODTMesherBoundary
  TestODTMesherDefaults
  TestODTMesherGlobal
  TestODTMesherGradation
  TestODTMesherImprovement
  TestODTMesherProgress
  TestODTMesherRegions
  TestODTMesherSizes
  TestODTMesherSlivers
  TestODTMesherValidity
  TestODTMeshOptimizer
  TestODTRobustness
  TestODTSizingField
  TestODTSurfaceRemesher
  TestODTSurfaceRepair)
foreach (test IN LISTS vtk_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE
    ODT::FiltersODT
    odtcore
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersGeneral
    VTK::CommonTransforms
    VTK::FiltersSources
    VTK::IOXML)
  # The core tests' shapes (odtTestShapes.h) for surfaces built in code.
  target_include_directories(${test} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core" "${PROJECT_SOURCE_DIR}/Testing")
  add_test(NAME vtk.${test} COMMAND ${test} "${PROJECT_SOURCE_DIR}/Data")
endforeach ()
