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

# cli.repair: odtmesh on broken surfaces (--surface-repair, --repair-only).
add_test(NAME cli.repair
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_repair.py
          --odtmesh $<TARGET_FILE:odtmesh>
          --data ${odt_data_dir}
          --tmp ${odt_tmp_root}/cli.repair)
set_tests_properties(cli.repair PROPERTIES TIMEOUT 600)

# pv.optimizer: the ODTMeshOptimizer proxy (on the mesher's own rough mesh,
# with a density grid, on a Tetrahedralize'd image).
add_test(NAME pv.optimizer
  COMMAND ${PVBATCH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_optimizer_plugin.py
          --plugin $<TARGET_FILE:ODTMesh>
          --data ${odt_data_dir})
set_tests_properties(pv.optimizer PROPERTIES TIMEOUT 300)

# cli.optimize: odtmesh --optimize on TetGen's -pq1.414 mesh (the tetgen
# program) as .mesh, .msh 2.2/4.1 and .vtu.
find_program(TETGEN_EXECUTABLE tetgen REQUIRED)
add_test(NAME cli.optimize
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_optimize.py
          --odtmesh $<TARGET_FILE:odtmesh>
          --tetgen ${TETGEN_EXECUTABLE}
          --data ${odt_data_dir}
          --tmp ${odt_tmp_root}/cli.optimize)
set_tests_properties(cli.optimize PROPERTIES TIMEOUT 300)

# cli.formats: every output format read back by meshio (Debian's, and the
# current PyPI release in a venv made on first use), Gmsh, VTK's readers,
# with the boundary tags and volume groups.
add_test(NAME cli.formats
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_formats.py
          --odtmesh $<TARGET_FILE:odtmesh>
          --data ${odt_data_dir}
          --tmp ${odt_tmp_root}/cli.formats
          --venv ${odt_tmp_root}/meshio-venv)
set_tests_properties(cli.formats PROPERTIES TIMEOUT 900)

# cli.write_safety: no lost or truncated file (collisions, full disk).
add_test(NAME cli.write_safety
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_write_safety.py
          --odtmesh $<TARGET_FILE:odtmesh>
          --data ${odt_data_dir}
          --tmp ${odt_tmp_root}/cli.write_safety)
set_tests_properties(cli.write_safety PROPERTIES TIMEOUT 300)

# py.module.*: the Python package odtmesh, without the plugin, in Debian's
# python3 (ParaView's vtkmodules), pvpython and pvbatch.
if (ODT_WRAP_PYTHON)
  foreach (interpreter python3 pvpython pvbatch)
    if (interpreter STREQUAL "python3")
      set(odt_interpreter ${SYSTEM_PYTHON3})
    elseif (interpreter STREQUAL "pvpython")
      set(odt_interpreter ${PVPYTHON_EXECUTABLE})
    else ()
      set(odt_interpreter ${PVBATCH_EXECUTABLE})
    endif ()
    add_test(NAME py.module.${interpreter}
      COMMAND ${odt_interpreter} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_module.py
              --data ${odt_data_dir}
              --tmp ${odt_tmp_root}/py.module.${interpreter})
    set_tests_properties(py.module.${interpreter} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/${ODT_PYTHON_DESTINATION}")
  endforeach ()
endif ()

# pv.mpi: the filters under `mpiexec -n 2 pvbatch --mpi` against a serial
# pvbatch run (Debian's OpenMPI; as root with --allow-run-as-root).
find_program(MPIEXEC_PROGRAM mpiexec)
if (MPIEXEC_PROGRAM)
  add_test(NAME pv.mpi
    COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_mpi.py
            --mpiexec ${MPIEXEC_PROGRAM}
            --pvbatch ${PVBATCH_EXECUTABLE}
            --plugin $<TARGET_FILE:ODTMesh>
            --data ${odt_data_dir}
            --tmp ${odt_tmp_root}/pv.mpi)
  # Two ranks on a 2-core machine: the suite runs it alone.
  set_tests_properties(pv.mpi PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endif ()

# pv.display_defaults: the sizing field as a slice, the history's relative
# columns, and the history's preferred view (the ODT Convergence Chart) and its defaults.
add_test(NAME pv.display_defaults
  COMMAND ${PVBATCH_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_display_defaults.py
          --plugin $<TARGET_FILE:ODTMesh>
          --data ${odt_data_dir})
set_tests_properties(pv.display_defaults PROPERTIES TIMEOUT 300)

# readme.*: every code block of README.md run as a user would (from a
# directory that looks like the repository's root, build/ being this build
# tree), its output checked against what the README says (test_readme.py).
# readme.blocks: every block has a marker and every marked example a check.
foreach (example blocks cli pvpython-graded pvpython-auto-density python-module cpp plugin-path)
  add_test(NAME readme.${example}
    COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_readme.py
            --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR}
            --tmp ${odt_tmp_root}/readme --only ${example}
            --pvpython ${PVPYTHON_EXECUTABLE} --cmake ${CMAKE_COMMAND})
  set_tests_properties(readme.${example} PROPERTIES TIMEOUT 600)
endforeach ()

odt_default_test_timeouts()
