# Tier 3: the ParaView plugin through pvbatch / the GUI, and the odtmesh
# command-line program (driven from Debian's /usr/bin/python3, which has
# vtkmodules and numpy; a pyenv/venv python3 on PATH usually does not).
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(PARAVIEW_EXECUTABLE paraview)
find_program(XVFB_RUN_EXECUTABLE xvfb-run)

set(odt_data_dir "${PROJECT_SOURCE_DIR}/Data")
set(odt_tmp_root "${CMAKE_CURRENT_BINARY_DIR}/tmp")

# pv.plugin: the ODTMesher proxy in pvbatch.
add_test(NAME pv.plugin
  COMMAND ${PVBATCH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py
          --plugin $<TARGET_FILE:ODTMesh>
          --data ${odt_data_dir})
set_tests_properties(pv.plugin PROPERTIES TIMEOUT 300)

# pv.remesher: the ODTSurfaceRemesher proxy and ODTMesher's RemeshBoundary.
add_test(NAME pv.remesher
  COMMAND ${PVBATCH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_remesher.py
          --plugin $<TARGET_FILE:ODTMesh>
          --data ${odt_data_dir})
set_tests_properties(pv.remesher PROPERTIES TIMEOUT 300)

# pv.gui: the real ParaView GUI under Xvfb (needs both programs).
if (PARAVIEW_EXECUTABLE AND XVFB_RUN_EXECUTABLE)
  add_test(NAME pv.gui
    COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_gui.py
            --paraview ${PARAVIEW_EXECUTABLE}
            --xvfb-run ${XVFB_RUN_EXECUTABLE}
            --plugin $<TARGET_FILE:ODTMesh>
            --data ${odt_data_dir}
            --tmp ${odt_tmp_root}/pv.gui
            --timeout 60)
  set_tests_properties(pv.gui PROPERTIES TIMEOUT 300)
endif ()

# cli.parameters: the ParaView XML's defaults and domains are the core's
# parameter tables' (and odtmesh --help documents every flag).
add_test(NAME cli.parameters
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_parameters.py
          --odtmesh $<TARGET_FILE:odtmesh>
          --plugin-dir ${PROJECT_SOURCE_DIR}/Plugin)
set_tests_properties(cli.parameters PROPERTIES TIMEOUT 60)

# cli.odtmesh: the command-line program, its output file and its errors.
add_test(NAME cli.odtmesh
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_odtmesh.py
          --odtmesh $<TARGET_FILE:odtmesh>
          --data ${odt_data_dir}
          --pvpython ${PVPYTHON_EXECUTABLE}
          --tmp ${odt_tmp_root}/cli.odtmesh)
set_tests_properties(cli.odtmesh PROPERTIES TIMEOUT 300)
