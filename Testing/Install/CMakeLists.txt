# install.consumer: cmake --install into a temporary prefix, then a program
# outside the project built against it with find_package(ODTMesh); the
# installed odtmesh, plugin and Python package.
find_program(LDD_EXECUTABLE ldd)
if (LDD_EXECUTABLE AND ODT_WRAP_PYTHON)
  add_test(NAME install.consumer
    COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_install.py
            --build ${PROJECT_BINARY_DIR}
            --consumer ${CMAKE_CURRENT_SOURCE_DIR}/consumer
            --data ${PROJECT_SOURCE_DIR}/Data
            --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp
            --cmake ${CMAKE_COMMAND}
            --pvpython ${PVPYTHON_EXECUTABLE})
  set_tests_properties(install.consumer PROPERTIES TIMEOUT 900)
endif ()

odt_default_test_timeouts()
