# The mesh-generation core: plain C++17 with Eigen, TetGen and LBFGS++; no
# VTK types. Static and position independent, linked into the VTK module and
# into the core tests. One folder per layer, each using only those above it:
#   Common/   types, geometry, exact predicates, density interface, random
#             numbers, memory estimates, the triangle grid and the boundary
#             guard (distance to / crossing of the boundary surface)
#   Mesh/     tetrahedral meshes: TetGen, the triangulators, quality measures
#   Improve/  mesh improvement of a tetrahedral mesh: quality measures, flips,
#             smoothing, insertion and contraction, the improvement stage
#   Surface/  the boundary surface: checks and repair, its features and
#             projections (the reference surface), remeshing
#   Sizing/   the automatic sizing field (local feature size, gradation)
#   Volume/   the volume optimisation: energy, L-BFGS, sampling, the stages
#             and the driver
#   IO/       files: the FEM mesh formats (Gmsh, Abaqus, Medit), reading
#             Gmsh and Medit tet meshes, and writing a file safely
#             (temporary file, checks, rename)
set(odt_core_folders Common IO Mesh Improve Surface Sizing Volume)
add_library(odtcore STATIC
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
  Volume/odtSizeControl.cxx
  Volume/odtSliverPerturbation.cxx
  Volume/odtSliverRelocation.cxx)
set_target_properties(odtcore PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach (folder IN LISTS odt_core_folders)
  target_include_directories(odtcore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/${folder}")
endforeach ()
target_include_directories(odtcore PRIVATE "${TETGEN_INCLUDE_DIR}")
target_include_directories(odtcore SYSTEM PUBLIC "${LBFGSPP_INCLUDE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(odtcore PUBLIC Eigen3::Eigen Threads::Threads PRIVATE "${TETGEN_LIBRARY}")
target_compile_options(odtcore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# CGAL (Debian's libcgal-dev, header-only, with GMP and MPFR for its exact
# predicates) is the surface repair's library: PMP's repair and hole filling,
# and the 3D alpha wrap. It is used in two files only (odtCGALSurface.h),
# built as their own object library so that CGAL's flags (-frounding-math)
# and headers reach no other file: every other object, and so every mesh of
# a valid surface, is compiled as before. The hole fairing solves with Eigen.
find_package(CGAL 5.5 REQUIRED)
add_library(odtcgal OBJECT Surface/odtCGALRepair.cxx Surface/odtCGALWrap.cxx)
set_target_properties(odtcgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(odtcgal PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Common" "${CMAKE_CURRENT_SOURCE_DIR}/Surface")
target_link_libraries(odtcgal PRIVATE CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(odtcgal PRIVATE CGAL_EIGEN3_ENABLED)
target_sources(odtcore PRIVATE $<TARGET_OBJECTS:odtcgal>)
# The libraries CGAL's objects need (its exact number types: GMP, MPFR),
# without its compile flags.
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
target_link_libraries(odtcore PRIVATE "${MPFR_LIBRARY}" "${GMP_LIBRARY}")
