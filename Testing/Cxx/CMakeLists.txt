# Tier 2: the VTK filters, on the shapes of Data/.
set(vtk_tests
  TestODTMesherBadInput
  TestODTMesherBoundary
  TestODTMesherGlobal
  TestODTMesherGradation
  TestODTMesherImprovement
  TestODTMesherProgress
  TestODTMesherSlivers
  TestODTMesherValidity
  TestODTRobustness
  TestODTSizingField
  TestODTSurfaceRemesher)
foreach (test IN LISTS vtk_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE
    ODT::FiltersODT
    odtcore
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersCore
    VTK::FiltersGeneral
    VTK::FiltersSources
    VTK::IOXML)
  add_test(NAME vtk.${test} COMMAND ${test} "${PROJECT_SOURCE_DIR}/Data")
endforeach ()
