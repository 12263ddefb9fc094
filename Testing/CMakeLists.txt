# Every test gets a timeout, so that a hang fails the run instead of holding
# CI until its job limit: ctest sets none by default. A directory's tests
# without their own TIMEOUT get OdtDefaultTestTimeout seconds, six times
# the longest of them on an idle 2-core machine (vtk.TestODTRobustness,
# 145 s), so that none takes more than a quarter of its timeout (issue 29).
set(OdtDefaultTestTimeout 900)
macro (odt_default_test_timeouts)
  get_property(_odt_tests DIRECTORY PROPERTY TESTS)
  foreach (_odt_test IN LISTS _odt_tests)
    get_test_property(${_odt_test} TIMEOUT _odt_timeout)
    if (NOT _odt_timeout)
      set_tests_properties(${_odt_test} PROPERTIES TIMEOUT ${OdtDefaultTestTimeout})
    endif ()
  endforeach ()
endmacro ()

add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(FEM)
add_subdirectory(Python)
add_subdirectory(Layers)
add_subdirectory(GUI)
add_subdirectory(Fuzz)
add_subdirectory(Install)
add_subdirectory(Benchmarks)
