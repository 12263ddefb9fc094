# Benchmarks: built with the project, run by hand (never timed in ctest).
add_executable(odt_benchmark odt_benchmark.cxx)
target_link_libraries(odt_benchmark PRIVATE
  odtcore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML
  VTK::ImagingCore)
target_compile_definitions(odt_benchmark PRIVATE "ODT_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
