// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMesher.h
 * @brief The volume mesher: its parameters, its result, and the driver that
 *        runs the stages (odtStages.h) on a shared OptimizationState.
 *
 * GenerateMesh runs:
 *  1. initialisation: the constrained Delaunay tetrahedralisation of the
 *     boundary alone, then rejection sampling of the interior points
 *     (odtSampler.h: their clearance from the boundary is relative to the
 *     local thickness, so thin domains are sampled, and a domain thinner
 *     than the sampling can resolve is an error); a sample TetGen cannot
 *     triangulate with the boundary (the first evaluation fails) is drawn
 *     again, farther from the boundary and without TetGen's Steiner points,
 *     up to four samplings (MesherResult::resamplings), before it is an
 *     error; GenerateMeshFrom starts from given points instead;
 *  2. the vertex stages of the chosen optimiser:
 *     - LBFGS: LocalODTStage (paper Algorithm 1);
 *     - GlobalODT: LocalODTStage, AnnealingStage (the rounds of Algorithm
 *       2), then a final LocalODTStage from the best state;
 *     - AVV: AVVStage (the baseline, eq. 2.3);
 *  3. the mesh stages on the frozen mesh: SliverPerturbationStage when
 *     sliverPerturbation is on, then ImprovementStage when
 *     qualityImprovement is on (odtImproveMesh.h: the output is then no
 *     longer Delaunay in general; MesherResult::delaunay says).
 * Every stage returns why it stopped (MesherResult::stages); progress,
 * history and abort go through one odt::Visitor. Steiner points TetGen adds
 * (possible with -Y only inside the domain) become free vertices and the
 * L-BFGS run restarts with them; they are counted in
 * MesherResult::steinerPoints; if a restart with them cannot be
 * triangulated, the run goes on from the state before them. All
 * coordinates are normalised (odt::Normalisation); the caller maps back.
 * A run whose estimated memory (odtMemory.h) exceeds maximumMemory is
 * refused before anything is allocated.
 */
#ifndef odtMesher_h
#define odtMesher_h

#include "odtDensity.h"
#include "odtImproveMesh.h"
#include "odtIncrementalTriangulator.h"
#include "odtRepairSurface.h"
#include "odtLBFGS.h"
#include "odtParameters.h"
#include "odtTriangulator.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include <cstdint>
#include <string>
#include <vector>

namespace odt
{

/// The optimiser run after the initial sampling.
enum class Optimizer
{
  AVV,      ///< averaged Voronoi vertices (Alliez et al. 2005), the baseline
  LBFGS,    ///< local ODT, paper Algorithm 1
  GlobalODT ///< L-BFGS + simulated annealing, paper Algorithm 2
};

const char* ToString(Optimizer optimizer);

/**
 * Parameters of the mesher, with their defaults (the member initialisers,
 * which every layer uses: the VTK class, the ParaView XML, odtmesh). The
 * ranges are in MesherParameterTable() (odtParameters.h), which check()
 * enforces. The first group is the driver's (GenerateMesh); the boundary
 * and density groups are the pipeline's (the VTK layer and odtmesh:
 * density floor, boundary remeshing).
 */
struct MesherParameters
{
  /// Which optimiser runs. Default GlobalODT.
  Optimizer optimizer = Optimizer::GlobalODT;
  /// Free points sampled inside. 0: the boundary's CDT alone. Default 1000,
  /// range [0, ∞).
  int numberOfInteriorPoints = 1000;
  /// L-BFGS (or AVV) iteration budget of the local phase. Default 200,
  /// range [0, ∞).
  int maxIterations = 200;
  /// Stop when ‖∇E‖ ≤ gradientTolerance·‖∇E(X⁽⁰⁾)‖. Default 1e-3, range [0, 1].
  double gradientTolerance = 1e-3;
  /// Seed of the interior sampling (and of every random choice after it).
  /// Default 0, range [0, 2³¹ − 1].
  std::uint64_t randomSeed = 0;
  /// L-BFGS memory. Default 7, range [1, 100].
  int lbfgsMemory = 7;
  /// Largest coordinate change on the first L-BFGS step after a (re)start,
  /// as a fraction of the mean spacing (V/N)^(1/3). Default 0.1, range (0, 1].
  double initialStepFraction = 0.1;

  /// GlobalODT: annealing rounds M. Default 20, range [0, ∞).
  int globalRounds = 20;
  /// GlobalODT: L-BFGS iterations per round. Default 20, range [1, ∞).
  int iterationsPerRound = 20;
  /// GlobalODT: L-BFGS iterations after the last round, from the best state.
  /// Default 30, range [0, ∞).
  int finalIterations = 30;
  /// GlobalODT: largest perturbation of a vertex, as a fraction of the mean
  /// length of its edges. Default 0.2 (the paper's), range (0, 1].
  double perturbationScale = 0.2;
  /// GlobalODT: initial temperature relative to the first local minimum's
  /// energy. Default 2.5e-7 (the paper's 1e-4 at E ≈ 403), range [0, ∞).
  double temperature = 2.5e-7;
  /// GlobalODT: T ← coolingFactor·T after a rejected round. Default 0.9,
  /// range (0, 1].
  double coolingFactor = 0.9;

  /// Run the sliver perturbation post-process (odtSliverPerturbation.h)
  /// after the optimiser. Default true.
  bool sliverPerturbation = true;
  /// Its dihedral-angle bound in degrees. Default 15, range (0, 60].
  double sliverAngleBound = 15.0;
  /// Its round budget. Default 60, range [0, ∞).
  int sliverRounds = 60;

  /// Threads of the energy, gradient and triangulation tests; 0: all
  /// hardware threads. The mesh and history do not depend on it. Default 0,
  /// range [0, 1024].
  int numberOfThreads = 0;

  /// Run the mesh-improvement stage (odtImproveMesh.h) after the optimiser
  /// and the sliver perturbation. Default true.
  bool qualityImprovement = true;
  /// Its parameters: dihedral targets (30° and 135°), passes (8 per
  /// objective), ODT relaxation sweeps (3), boundary sliding (off here; the
  /// pipeline turns it on with remeshBoundary and
  /// boundaryVertexSliding). Defaults and ranges in ImproveParameters.
  ImproveParameters improvement;

  /// Pipeline: repair of a broken input surface before anything else
  /// (odtRepairSurface.h): SurfaceRepair Off / Auto (default: a valid
  /// surface untouched) / Wrap, and SurfaceTolerance (1e-3 of the diagonal).
  SurfaceRepairParameters surfaceRepair;

  /// Pipeline: remesh the boundary first (odtSurfaceRemesher.h; paper
  /// Algorithm 1 step 1); false keeps the input triangles. Default true.
  bool remeshBoundary = true;
  /// Pipeline, with remeshBoundary: one size field for the boundary and the
  /// interior (odtShapeSizing.h, issue 34: thin parts get an interior
  /// layer, the interior follows a boundary refined for shape, and
  /// NumberOfInteriorPoints becomes a target the shape may exceed). Default
  /// false while it is unfinished (the thin plate of
  /// vtk.TestODTMesherThinParts: mean radius ratio 0.82 below the 0.87
  /// target, 84 s): off, every mesh is the one without it, bit for bit. Not
  /// in the parameter table (no ParaView or odtmesh option yet).
  bool shapeSizing = false;
  /// Pipeline, with remeshBoundary: boundary vertices; 0 matches
  /// numberOfInteriorPoints (MatchingSurfacePoints) or targetEdgeLength;
  /// 1..3 are raised to 4. Default 0, range [0, ∞).
  int numberOfSurfacePoints = 0;
  /// Pipeline: h₀, the edge length wanted where the density is largest, in
  /// the coordinates of the surface given to MeshSurface (the VTK layer
  /// converts from the input's units); the interior point count follows
  /// (odtSizeControl.h). 0 uses numberOfInteriorPoints. Default 0, range
  /// [0, ∞).
  double targetEdgeLength = 0.0;
  /// Pipeline: the largest edge length wanted (same coordinates), a cap
  /// where the density is low; 0: none. Default 0, range [0, ∞).
  double maximumEdgeLength = 0.0;
  /// Pipeline, with remeshBoundary: sharp-edge angle in degrees (the angle
  /// between the normals of an edge's two triangles). Default 60, range
  /// [0, 180].
  double featureAngle = 60.0;
  /// Pipeline, with remeshBoundary and qualityImprovement: let the
  /// improvement slide boundary vertices inside their flat face or along
  /// their straight feature line (improvement.boundaryVertexSliding). Without
  /// remeshBoundary the input triangles are kept. Default true.
  bool boundaryVertexSliding = true;
  /// Pipeline: the gradation bound g of the density's sizes
  /// (odtShapeSizing.h, AddDensityGrading): the size h = h₀·(ρ/ρ_max)^(-1/5)
  /// the density asks is replaced by min over y of (h(y) + g·|x − y|), so
  /// it grows by at most g per unit length away from small sizes and two
  /// neighbouring edges differ by a factor of about 1 + g at most, as the
  /// sizing fields of Gmsh and CGAL bound theirs. Where the density falls
  /// faster (the paper's Figure 8 density falls by 1e-9 from the centre to
  /// the cube's faces) the density is raised: without the bound that
  /// boundary is remeshed with 49 vertices around a fine interior. With
  /// numberOfInteriorPoints the count is kept (h₀ is raised); with
  /// targetEdgeLength the count grows. 0: the density as given. Default
  /// 0.4 (the sizing field's), range [0, ∞).
  double densityGradation = 0.4;
  /// Pipeline: ρ is raised to at least densityFloor × max ρ (cubic B-splines
  /// undershoot; ρ must stay positive). Default DefaultDensityFloor (1e-6),
  /// range [1e-12, 1].
  double densityFloor = DefaultDensityFloor;
  /// Memory limit in MB: a run whose estimated peak (odtMemory.h) is larger
  /// is refused before anything is allocated. 0 (default) = the memory
  /// available when the run starts. Range [0, ∞).
  double maximumMemory = 0.0;

  /// Empty when usable, else the reason.
  std::string check() const;
};

/// The user-visible parameters of MesherParameters: properties, flags,
/// ranges, help (see odtParameters.h).
const ParameterTable<MesherParameters>& MesherParameterTable();

/// What one stage of a run did (MesherResult::stages).
struct StageReport
{
  const char* name = "";
  StopReason reason = StopReason::Failed;
  int iterations = 0; ///< iterations, or rounds for the mesh stages
  double seconds = 0.0;
};

struct MesherResult
{
  /// Empty on success; otherwise why no mesh was produced (mesh is empty).
  /// An abort before the optimisation started (while sampling) is not an
  /// error: stopReason is Aborted and the mesh is empty.
  std::string error;
  TetMesh mesh;
  std::vector<double> density; ///< ρ at every mesh point
  double energy = 0.0;
  int iterations = 0;
  int evaluations = 0; ///< energy evaluations, i.e. triangulations
  int memoryResets = 0;
  int steinerPoints = 0;
  /// Samplings of the interior points thrown away because TetGen could not
  /// triangulate them with the boundary (each new one keeps farther from it).
  int resamplings = 0;
  StopReason stopReason = StopReason::Converged;
  double initialGradientNorm = 0.0;
  double finalGradientNorm = 0.0;
  double initialEnergy = 0.0;
  std::vector<IterationRecord> history;
  int acceptedRounds = 0; ///< GlobalODT rounds whose result was accepted
  double localEnergy = 0.0; ///< GlobalODT: energy of the first local minimum
  /// Energy at the end of the optimiser, before sliver perturbation and
  /// improvement (energy is that of the output mesh).
  double optimizerEnergy = 0.0;
  /// Sliver perturbation: rounds run, moves kept, tets below the bound with
  /// a free vertex left, tets below the bound with 4 boundary vertices, time.
  int sliverRounds = 0;
  int sliverMovesKept = 0;
  int slivers = 0;
  int lockedSlivers = 0;
  double sliverSeconds = 0.0;
  /// Mesh improvement: what it did (no passes when it did not run).
  ImproveOutcome improvement;
  /// Whether the output is a constrained Delaunay triangulation: every face
  /// shared by two tetrahedra is locally Delaunay (IsConstrainedDelaunay,
  /// exact). True for TetGen's CDT; in general false after improvement.
  bool delaunay = true;
  double seconds = 0.0;
  double triangulationSeconds = 0.0; ///< time spent inside the Triangulator
  /// What the incremental triangulator did over the run: its full builds by
  /// reason, local re-triangulations, kept faces (all zero with another
  /// triangulator). FullRebuilds() of it is the output's Rebuilds.
  RelocationStatistics relocation;
  /// The stages that ran, in order, with why each stopped.
  std::vector<StageReport> stages;
  /// Per tet: its solid region (odtSurfaceComponents.h: one per odd-depth
  /// component of the boundary, in their order), and how many there are.
  std::vector<int> regions;
  int numberOfRegions = 0;
};

/**
 * Mesh the domain bounded by `boundary` (normalised coordinates, closed,
 * oriented, validated by CheckAndRepairSurface). The boundary may have
 * several components: every body is meshed, cavities stay empty (TetGen
 * gets a hole point in each, and the sampler draws only in the tets that
 * remain). `triangulator` may be null: then the incremental triangulator
 * (odtIncrementalTriangulator.h) is used, with the hole points; pass a
 * TetGenTriangulator to rebuild from scratch at every evaluation (a
 * caller's own triangulator must know the cavities itself). Never throws;
 * on failure `result.error` says why.
 */
void GenerateMesh(const SurfaceMesh& boundary, const DensityField& density, const MesherParameters& parameters,
  MesherResult& result, Visitor* visitor = nullptr, Triangulator* triangulator = nullptr);

/// The free points a run starts from when they are given instead of
/// sampled (the mesh optimiser, odtOptimizeMesh.h).
struct GivenStart
{
  /// Inside the domain, clear of every constraining triangle.
  std::vector<Vec3> freePoints;
  /// The domain's volume (for the mean spacing the L-BFGS steps scale with).
  double volume = 0.0;
};

/**
 * The same driver and stages as GenerateMesh, started from `start` instead
 * of sampling (parameters.numberOfInteriorPoints is not used). `constraints`
 * holds the locked vertices (never moved) and every constraining triangle on
 * them: the domain boundary, and interior faces to keep (region interfaces),
 * which every stage keeps as it keeps the boundary. The first
 * triangulation, of the locked and the free points together, is TetGen's
 * constrained Delaunay tetrahedralisation; the incremental triangulator
 * follows the moves from there. Never throws; on failure `result.error`
 * says why.
 */
void GenerateMeshFrom(const SurfaceMesh& constraints, const GivenStart& start, const DensityField& density,
  const MesherParameters& parameters, MesherResult& result, Visitor* visitor = nullptr,
  Triangulator* triangulator = nullptr);

} // namespace odt

#endif
