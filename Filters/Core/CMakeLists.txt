# The mesh-generation core: plain C++17 with Eigen, TetGen and LBFGS++; no
# VTK types. One static, position-independent library per folder, each with
# its own include folder and linked only to the layers below it, so that an
# upward #include does not compile (Testing/Layers checks that it does not).
# The layers, from the ground up (a folder includes only from lower layers,
# never from its own layer's other folders):
#   0 Common/   types, geometry, exact predicates, density interface, random
#               numbers, memory estimates, the triangle grid and the boundary
#               guard (distance to / crossing of the boundary surface)
#   1 Mesh/     tetrahedral meshes: TetGen, the triangulators, quality measures
#   2 Surface/  the boundary surface: checks and repair, its features and
#               projections (the reference surface), remeshing
#   2 Improve/  mesh improvement of a tetrahedral mesh: quality measures, flips,
#               smoothing, insertion and contraction, the improvement stage
#   2 IO/       files: the FEM mesh formats (Gmsh, Abaqus, Medit), reading
#               Gmsh and Medit tet meshes, and writing a file safely
#               (temporary file, checks, rename)
#   2 Sizing/   the automatic sizing field (local feature size, gradation)
#   3 Volume/   the volume optimisation: energy, L-BFGS, sampling, the stages
#               and the driver
# Libraries odt_common ... odt_volume; odtcore links them all (the tests and
# the programs that use the whole core).
set(odt_core_layer_Common 0)
set(odt_core_layer_Mesh 1)
set(odt_core_layer_Surface 2)
set(odt_core_layer_Improve 2)
set(odt_core_layer_IO 2)
set(odt_core_layer_Sizing 2)
set(odt_core_layer_Volume 3)
set(odt_core_folders Common Mesh Surface Improve IO Sizing Volume)

# Every source of the core, by folder; odt_core_library() takes its folder's.
set(odt_core_sources
  Common/odtBoundaryGuard.cxx
  Common/odtMemory.cxx
  Common/odtDensity.cxx
  Common/odtPredicates.cxx
  Common/odtSpatialOrder.cxx
  Common/odtThreads.cxx
  Common/odtTriangleGrid.cxx
  Common/odtTypes.cxx
  Common/odtVisitor.cxx
  IO/odtMeshFiles.cxx
  IO/odtMeshFormats.cxx
  IO/odtSafeFile.cxx
  Improve/odtBoundarySliding.cxx
  Improve/odtCavity.cxx
  Improve/odtImproveMesh.cxx
  Improve/odtLockedSliverInsertion.cxx
  Improve/odtImproveQuality.cxx
  Improve/odtTopologicalMoves.cxx
  Improve/odtVertexInsertion.cxx
  Improve/odtVertexSmoothing.cxx
  Mesh/odtBoundaryFaces.cxx
  Mesh/odtDelaunayCheck.cxx
  Mesh/odtDelaunayRepair.cxx
  Mesh/odtIncrementalRepair.cxx
  Mesh/odtIncrementalTriangulator.cxx
  Mesh/odtMeshEnergy.cxx
  Mesh/odtMeshFaces.cxx
  Mesh/odtQuality.cxx
  Mesh/odtQualityFloor.cxx
  Mesh/odtRegions.cxx
  Mesh/odtTetGenCall.cxx
  Mesh/odtRelocationTolerance.cxx
  Mesh/odtTetGenTerminate.cxx
  Mesh/odtTetrahedralization.cxx
  Mesh/odtTriangulator.cxx
  Mesh/odtPointInsertion.cxx
  Sizing/odtSizingField.cxx
  Surface/odtCrowdedSpots.cxx
  Surface/odtReferenceSurface.cxx
  Surface/odtRepairSurface.cxx
  Surface/odtSurfaceCheck.cxx
  Surface/odtSurfaceComponents.cxx
  Surface/odtSurfaceRemesher.cxx
  Surface/odtRemesher.cxx
  Surface/odtRemesherCollapse.cxx
  Surface/odtRemesherFlip.cxx
  Surface/odtRemesherProject.cxx
  Surface/odtRemesherSmooth.cxx
  Surface/odtRemesherSplit.cxx
  Surface/odtSurfaceRepair.cxx
  Surface/odtSurfaceTidy.cxx
  Volume/odtAVV.cxx
  Volume/odtEnergy.cxx
  Volume/odtGlobalODT.cxx
  Volume/odtImprovementStage.cxx
  Volume/odtLBFGS.cxx
  Volume/odtLocalODT.cxx
  Volume/odtMesher.cxx
  Volume/odtOptimizationState.cxx
  Volume/odtOptimizeMesh.cxx
  Volume/odtPipeline.cxx
  Volume/odtSampler.cxx
  Volume/odtShapeSizing.cxx
  Volume/odtSizeControl.cxx
  Volume/odtSliverPerturbation.cxx
  Volume/odtSliverRelocation.cxx)

find_package(Threads REQUIRED)
set_property(GLOBAL PROPERTY ODT_CORE_LIBRARIES "")

# odt_core_library(<Folder> [DEPENDS <odt_lib>...] [PRIVATE_DEPENDS <lib>...])
# The library odt_<folder> of the sources under <Folder>/, with <Folder>/ as
# its only include folder. DEPENDS: the core libraries its headers include
# (PUBLIC); PRIVATE_DEPENDS: those only its sources include, and third-party
# libraries. A core library of the same or a higher layer is a configure
# error: the layer order above is the one the link graph may follow.
function (odt_core_library folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEPENDS;PRIVATE_DEPENDS")
  string(TOLOWER "${folder}" lower)
  set(name "odt_${lower}")
  set(layer "${odt_core_layer_${folder}}")
  if (layer STREQUAL "")
    message(FATAL_ERROR "odt_core_library: ${folder} has no layer (odt_core_layer_${folder})")
  endif ()
  get_property(odt_libraries GLOBAL PROPERTY ODT_CORE_LIBRARIES)
  foreach (dep IN LISTS arg_DEPENDS arg_PRIVATE_DEPENDS)
    if (dep MATCHES "^odt_" AND NOT dep IN_LIST odt_libraries AND NOT dep IN_LIST odt_core_third_party)
      message(FATAL_ERROR "${name} links ${dep}, not a core library declared before it "
        "(declare the lower layers first)")
    endif ()
    if (dep IN_LIST odt_libraries)
      get_property(dep_layer TARGET "${dep}" PROPERTY ODT_LAYER)
      get_property(dep_folder TARGET "${dep}" PROPERTY ODT_FOLDER)
      if (NOT dep_layer LESS layer)
        message(FATAL_ERROR "${name} (${folder}, layer ${layer}) may not link ${dep} "
          "(${dep_folder}, layer ${dep_layer}): a folder uses only lower layers")
      endif ()
    endif ()
  endforeach ()
  set(sources ${odt_core_sources})
  list(FILTER sources INCLUDE REGEX "^${folder}/")
  add_library("${name}" STATIC ${sources})
  set_target_properties("${name}" PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    ODT_LAYER "${layer}"
    ODT_FOLDER "${folder}")
  target_include_directories("${name}" PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/${folder}")
  target_link_libraries("${name}" PUBLIC ${arg_DEPENDS} PRIVATE ${arg_PRIVATE_DEPENDS})
  target_compile_options("${name}" PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  set_property(GLOBAL APPEND PROPERTY ODT_CORE_LIBRARIES "${name}")
endfunction ()

# TetGen stays behind the core: its headers are private to the three folders
# that include tetgen.h (Common: Shewchuk's exact predicates, exactinit();
# Mesh: the TetGen calls, odtTetGenCall; Sizing: the Delaunay
# tetrahedralisation of its surface samples, read from the tetgenio that
# Mesh's detail::CallTetGen fills).
add_library(odt_tetgen INTERFACE)
target_include_directories(odt_tetgen INTERFACE "${TETGEN_INCLUDE_DIR}")
target_link_libraries(odt_tetgen INTERFACE "${TETGEN_LIBRARY}")
# LBFGS++ (header-only): only Volume/odtLBFGS.cxx includes it.
add_library(odt_lbfgspp INTERFACE)
target_include_directories(odt_lbfgspp SYSTEM INTERFACE "${LBFGSPP_INCLUDE_DIR}")
set(odt_core_third_party odt_tetgen odt_lbfgspp)

odt_core_library(Common
  DEPENDS Eigen3::Eigen Threads::Threads
  PRIVATE_DEPENDS odt_tetgen)
odt_core_library(Mesh
  DEPENDS odt_common
  PRIVATE_DEPENDS odt_tetgen)
odt_core_library(Surface
  DEPENDS odt_mesh odt_common)

# CGAL (Debian's libcgal-dev, header-only, with GMP and MPFR for its exact
# predicates) is the surface repair's library: PMP's repair and hole filling,
# and the 3D alpha wrap. It is used in two files only (odtCGALSurface.h),
# built as their own object library inside odt_surface so that CGAL's flags
# (-frounding-math) and headers reach no other file: every other object, and
# so every mesh of a valid surface, is compiled as before. The hole fairing
# solves with Eigen.
find_package(CGAL 5.5 REQUIRED)
add_library(odtcgal OBJECT Surface/odtCGALRepair.cxx Surface/odtCGALWrap.cxx)
set_target_properties(odtcgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(odtcgal PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common" "${CMAKE_CURRENT_SOURCE_DIR}/Surface")
target_link_libraries(odtcgal PRIVATE CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(odtcgal PRIVATE CGAL_EIGEN3_ENABLED)
target_sources(odt_surface PRIVATE $<TARGET_OBJECTS:odtcgal>)
# The sanitizer tier (scripts/check-sanitizers.sh) turns this off: CGAL's
# templates under ASan + UBSan took 943 s and 827 s for these two files alone
# on the 2-core machine, more than all our other objects together. Only the
# bridge's own 400 lines of copying between our arrays and CGAL's are then
# left uninstrumented; the repair's logic (odtRepairSurface.cxx) is not.
option(ODT_SANITIZE_CGAL_BRIDGE "Compile the CGAL bridge with the sanitizers of CMAKE_CXX_FLAGS" ON)
if (NOT ODT_SANITIZE_CGAL_BRIDGE)
  target_compile_options(odtcgal PRIVATE -fno-sanitize=all)
endif ()
# The libraries CGAL's objects need (its exact number types: GMP, MPFR),
# without its compile flags.
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
target_link_libraries(odt_surface PRIVATE "${MPFR_LIBRARY}" "${GMP_LIBRARY}")
odt_core_library(Improve
  DEPENDS odt_mesh odt_common)
odt_core_library(IO
  DEPENDS odt_common
  PRIVATE_DEPENDS odt_mesh)
odt_core_library(Sizing
  DEPENDS odt_common
  PRIVATE_DEPENDS odt_mesh odt_tetgen)
odt_core_library(Volume
  DEPENDS odt_surface odt_improve odt_sizing odt_mesh odt_common
  PRIVATE_DEPENDS odt_lbfgspp)

# Every source belongs to a folder's library.
set(odt_core_unclaimed ${odt_core_sources})
foreach (folder IN LISTS odt_core_folders)
  list(FILTER odt_core_unclaimed EXCLUDE REGEX "^${folder}/")
endforeach ()
if (odt_core_unclaimed)
  message(FATAL_ERROR "Core sources outside the folders ${odt_core_folders}: ${odt_core_unclaimed}")
endif ()

# The whole core, for the tests and programs that use all of it (listed from
# the ground up: its users' include paths keep the order they had when the
# core was one library).
add_library(odtcore INTERFACE)
target_link_libraries(odtcore INTERFACE
  odt_common odt_io odt_mesh odt_improve odt_surface odt_sizing odt_volume)
