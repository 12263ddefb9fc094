# The core's layers (Filters/Core/CMakeLists.txt), checked two ways.
#
# layers.include_graph: every #include under Filters/Core names a header of
# its own folder or of a lower layer (check_layers.py, over the sources, with
# the layer table the libraries were declared with); layers.include_graph_selftest:
# the script finds planted violations (an upward, a sibling, a relative-path
# and a VTK include) and none in a clean tree.
#
# layers.upward_include, layers.sibling_include: the libraries' include paths
# make an upward include fail to compile. A probe source, compiled with the
# usage requirements of one core library, includes a header of a layer above
# it (or beside it); the test builds that probe (a target outside `all`) and
# passes only if the compiler reports that header as not found. Any other
# outcome (it compiles, or fails for another reason) fails the test.
# layers.downward_include: the control, a probe that includes its own and
# lower layers' headers and must compile, so that the failures above come
# from the layering and not from a broken probe.

get_property(odt_core_libraries GLOBAL PROPERTY ODT_CORE_LIBRARIES)
set(odt_layer_args)
foreach (library IN LISTS odt_core_libraries)
  get_property(folder TARGET "${library}" PROPERTY ODT_FOLDER)
  get_property(layer TARGET "${library}" PROPERTY ODT_LAYER)
  list(APPEND odt_layer_args --layer "${folder}=${layer}")
endforeach ()

add_test(NAME layers.include_graph
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          --core ${PROJECT_SOURCE_DIR}/Filters/Core
          ${odt_layer_args}
          --above ${PROJECT_SOURCE_DIR}/Filters
          --above ${PROJECT_SOURCE_DIR}/IO)
add_test(NAME layers.include_graph_selftest
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)

# odt_layer_probe(<test> LIBRARY <odt_lib> INCLUDES <header>... [EXPECT_MISSING <header>])
# An object library odt_probe_<test> outside `all`: one source, written here,
# that includes the headers, linked to LIBRARY. The test builds it; with
# EXPECT_MISSING it passes only on the compiler's "not found" for that header
# (GCC: "h: No such file or directory", Clang: "'h' file not found"),
# without it, only when the probe compiles.
function (odt_layer_probe test)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LIBRARY;EXPECT_MISSING" "INCLUDES")
  set(source "${CMAKE_CURRENT_BINARY_DIR}/odt_probe_${test}.cxx")
  set(text "// Written by Testing/Layers/CMakeLists.txt: compiled as ${arg_LIBRARY} sees the core.\n")
  foreach (header IN LISTS arg_INCLUDES)
    string(APPEND text "#include \"${header}\"\n")
  endforeach ()
  string(APPEND text "int odt_probe_${test}() { return 0; }\n")
  file(WRITE "${source}.in" "${text}")
  configure_file("${source}.in" "${source}" COPYONLY)
  add_library("odt_probe_${test}" OBJECT EXCLUDE_FROM_ALL "${source}")
  target_link_libraries("odt_probe_${test}" PRIVATE "${arg_LIBRARY}")
  add_test(NAME "layers.${test}"
    COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target "odt_probe_${test}")
  # One build of the tree at a time.
  set_tests_properties("layers.${test}" PROPERTIES RESOURCE_LOCK odt_build_tree TIMEOUT 300)
  if (arg_EXPECT_MISSING)
    string(REPLACE "." "\\." header_regex "${arg_EXPECT_MISSING}")
    set_tests_properties("layers.${test}" PROPERTIES
      PASS_REGULAR_EXPRESSION "${header_regex}: No such file or directory;'${header_regex}' file not found")
  endif ()
endfunction ()

# Common (layer 0) including the volume driver (Volume, layer 3).
odt_layer_probe(upward_include LIBRARY odt_common
  INCLUDES odtTypes.h odtMesher.h EXPECT_MISSING odtMesher.h)
# Surface and Improve are siblings (layer 2): neither sees the other.
odt_layer_probe(sibling_include LIBRARY odt_surface
  INCLUDES odtSurfaceRemesher.h odtImproveMesh.h EXPECT_MISSING odtImproveMesh.h)
# Volume sees its own and every layer it links: the probes above are sound.
odt_layer_probe(downward_include LIBRARY odt_volume
  INCLUDES odtMesher.h odtSurfaceRemesher.h odtImproveMesh.h odtQuality.h odtTypes.h)

odt_default_test_timeouts()
