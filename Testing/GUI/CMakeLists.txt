# Tier 4: the ParaView GUI itself (gui.*), an XML event playback per test
# (ParaView's own --test-script), under Xvfb, with the checks that playback
# cannot make done in the GUI's Python (gui_checks.py, PyQt5) and the
# render view compared with a baseline image (Testing/Data/Baseline/).
# Re-recording: docs/testing.md, "GUI tests".
find_program(PARAVIEW_EXECUTABLE paraview)
find_program(XVFB_RUN_EXECUTABLE xvfb-run)
find_program(TETGEN_EXECUTABLE tetgen)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if (NOT (PARAVIEW_EXECUTABLE AND XVFB_RUN_EXECUTABLE AND TETGEN_EXECUTABLE AND SYSTEM_PYTHON3))
  message(STATUS "gui.* tests skipped: paraview, xvfb-run, tetgen or /usr/bin/python3 not found")
  return()
endif ()

set(odt_gui_baselines "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")

# odt_gui_test(NAME [BASELINE file.png] [ARGS ...]): gui.NAME plays NAME.xml.
function (odt_gui_test name)
  cmake_parse_arguments(arg "" "BASELINE" "ARGS" ${ARGN})
  set(baseline)
  if (arg_BASELINE)
    set(baseline --baseline "${odt_gui_baselines}/${arg_BASELINE}")
  endif ()
  add_test(NAME gui.${name}
    COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/gui_test.py
            --xml ${CMAKE_CURRENT_SOURCE_DIR}/${name}.xml
            --paraview ${PARAVIEW_EXECUTABLE}
            --xvfb-run ${XVFB_RUN_EXECUTABLE}
            --tetgen ${TETGEN_EXECUTABLE}
            --plugin-dir $<TARGET_FILE_DIR:ODTMesh>
            --plugin-xml ${PROJECT_SOURCE_DIR}/Plugin
            --data ${PROJECT_SOURCE_DIR}/Data
            --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/gui.${name}
            --timeout 150
            ${baseline} ${arg_ARGS})
  set_tests_properties(gui.${name} PROPERTIES TIMEOUT 200 LABELS gui)
endfunction ()

odt_gui_test(mesher BASELINE gui_mesher.png)
odt_gui_test(panel)
odt_gui_test(abort)
odt_gui_test(broken_surface
  ARGS --expect-error "vtkODTMesher" --expect-error "vtkODTMeshOptimizer")
odt_gui_test(optimizer BASELINE gui_optimizer.png)

odt_default_test_timeouts()
