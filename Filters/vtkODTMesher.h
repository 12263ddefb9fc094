// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkODTMesher
 * @brief   Graded tetrahedral mesh of a closed surface by Optimal Delaunay
 *          Triangulation (Chen, Wang, Levy, Liu, Sun 2014).
 *
 * vtkODTMesher fills the volume enclosed by a closed triangle surface with
 * tetrahedra whose size follows a density ρ. It remeshes the boundary
 * (RemeshBoundary), samples the interior points, moves them to minimise the
 * weighted ODT energy (paper eq. 2.5) with the chosen Optimizer, then
 * perturbs the slivers (SliverPerturbation) and improves the mesh
 * (QualityImprovement). The surface may have several closed components:
 * nested ones are cavities and bodies inside cavities (odd depth solid, even
 * depth cavity), disjoint ones separate bodies; every body is meshed,
 * cavities stay empty. The algorithms are described in
 * Filters/Core/Volume/odtMesher.h and docs/algorithm.md.
 *
 * Ports:
 * - input 0 (required): vtkPolyData, a closed, manifold, self-intersection
 *   free triangle surface. Polygons are triangulated and coincident points
 *   merged first. An inconsistently oriented surface is re-oriented (with a
 *   warning); inward-facing surfaces are flipped.
 * - input 1 (optional): vtkImageData whose point scalar array (selected with
 *   SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
 *   name), default: the active scalars; a name the grid does not have is an
 *   error) is the density ρ, read through trivariate cubic B-spline
 *   interpolation (vtkImageBSplineCoefficients +
 *   vtkImageBSplineInterpolator) and clamped below (DensityFloor); outside
 *   the grid the nearest grid value is used and a warning says how much of
 *   the domain the grid misses. Without this port ρ ≡ 1.
 * - output 0: vtkUnstructuredGrid of VTK_TETRA cells. The first points are the
 *   input surface's (merged) points in their order (with RemeshBoundary, the
 *   remeshed surface's; with BoundaryVertexSliding some of those slide within
 *   their face or feature line), then the interior points.
 * - output 1: vtkTable, the convergence history, one row per iteration of
 *   every optimiser: `Iteration`, `Round` (0 for the local phase and AVV,
 *   1..GlobalRounds for the annealing rounds, GlobalRounds + 1 for the final
 *   L-BFGS), `Energy` and `GradientNorm` (in the input's units),
 *   `ConnectivityChanges` (vertices whose 1-ring changed since the previous
 *   row), `Accepted` (1 if the row's annealing round was accepted; 1 outside
 *   rounds), `Seconds` (elapsed since the start; the only column that is not
 *   reproducible run to run), `RelativeEnergy` (Energy / the first row's)
 *   and `RelativeGradientNorm` (GradientNorm / the first row's): unit-free,
 *   1 at the start.
 * - output 2: vtkPolyData, the boundary of the mesh: its boundary triangles
 *   (faces of exactly one tetrahedron), outward, on the first points of
 *   output 0 (a boundary vertex has the same id in both), with cell arrays
 *   `BoundaryId` (the boundary tag, see BoundaryIdArray), `TetId` (the
 *   tetrahedron of output 0 the face belongs to) and `FaceIndex` (which of
 *   its faces, in vtkTetra's numbering: TetId and FaceIndex are Exodus side
 *   sets and Abaqus element surfaces). The input's point arrays pass through
 *   to the vertices that are input points; new vertices of a remeshed
 *   boundary get 0.
 *
 * Output arrays:
 * - cell `RadiusRatio`: 3·r/R (inradius r, circumradius R); 1 for the regular
 *   tetrahedron, 0 for a degenerate one. Computed by Verdict (vtkMeshQuality
 *   RadiusRatio, which is R/(3r)) and inverted.
 * - cell `MinDihedralAngle`, `MaxDihedralAngle`: the smallest and largest of
 *   the six dihedral angles, in degrees; the regular tetrahedron has 70.53°
 *   for both. Computed by the core (odtQuality.h): Verdict has no maximum,
 *   and its tet MinAngle is not the smallest dihedral angle on about a third
 *   of the tets (checked against an independent computation).
 * - cell `Volume`: signed volume in the input's units (Verdict); positive.
 * - cell `Sliver`: 1 where MinDihedralAngle < SliverAngleBound, else 0.
 * - cell `RegionId`: the solid region of the tet, 1..Regions, one per
 *   odd-depth component of the boundary in their order (a body; its
 *   cavities belong to it); from 1 like the FEM writers' volume groups.
 * - point `Density`: the density the mesh was made for at the vertex, in the
 *   grid's units: ρ after DensityFloor, MaximumEdgeLength's cap and
 *   DensityGradation's bound.
 * - point `BoundaryPoint`: 1 for the locked input surface vertices, else 0.
 * - point `InputPointId`: the input point each boundary vertex is (input
 *   points no triangle uses, and exact duplicates, are not in the output:
 *   the boundary vertices are the others, in input order), -1 for interior
 *   points and for new vertices of a remeshed boundary.
 * - field, the run: `ODTEnergy` (final energy in the input's units, see
 *   odtEnergy.h for the exact quadrature), `Iterations` (of all phases; the
 *   history has one row each), `StopReason` (why the optimiser stopped, a
 *   string), `Optimizer` (a string), `AcceptedRounds` (GLOBAL_ODT),
 *   `OptimizerEnergy` (the energy before sliver perturbation and
 *   improvement, which may raise it a little; with both off it equals
 *   ODTEnergy), `SteinerPoints` (points TetGen added, kept as free
 *   vertices), `Resamplings` (samplings of the interior points redrawn
 *   because TetGen could not triangulate them with the boundary),
 *   `Delaunay` (1 when every interior face of the output is locally
 *   Delaunay, exactly checked; 0 in general after QualityImprovement).
 * - field, the improvement: `ImprovementOperations`, `InsertedPoints`,
 *   `RemovedPoints`, `LockedSliverInsertions` (the locked slivers, four
 *   boundary vertices below the sliver bound, whose neighbourhood got an
 *   interior vertex), `LockedSliverInsertionDropped` (1 when that cost more
 *   than 0.01 of mean radius ratio and was dropped),
 *   `TetsOutsideDihedralTargets` (tets with an angle outside
 *   [MinimumDihedralTarget, MaximumDihedralTarget]).
 * - field, the quality of the final mesh: `MinDihedralAngle`,
 *   `MaxDihedralAngle`, `MeanRadiusRatio`, `MinRadiusRatio`,
 *   `SliversBelow10`, `SliversBelow20`, `SliversBelowBound` (below
 *   SliverAngleBound), `LockedSlivers` (those of them whose four vertices
 *   are on the boundary: only a better boundary mesh removes them),
 *   `SliverAngleBound`.
 * - field, the domain and its boundary: `Regions` (solid regions),
 *   `DensityGraded` (1 when DensityGradation raised the density somewhere),
 *   `TargetEdgeLength` (the edge length h₀ expected where the density is
 *   largest, input units: the one asked, or the one NumberOfInteriorPoints
 *   gives), `InteriorPoints` (sampled), `BoundaryRemeshed` (1 with
 *   RemeshBoundary), `BoundaryMinTriangleAngle` and
 *   `BoundaryMeanMinTriangleAngle` (degrees; the mean over the boundary
 *   triangles of their smallest angle), `BoundaryFilledNoiseSpots` (with
 *   RemeshBoundary: the spots where a scan crumples below the size, cut
 *   out of the input and filled by a fan before remeshing; 0 otherwise);
 *   and of the surface repair (SurfaceRepair): `SurfaceRepairs` (text),
 *   `HolesFilled`, `NonManifoldEdgesResolved`, `IntersectionsResolved`,
 *   `FacesReoriented`, `FacesDiscarded`, `SurfaceDistance` (relative to the
 *   diagonal; all 0 when the surface was valid).
 *
 * Parameters: each setter below states its default and range; both come
 * from odt::MesherParameters (its member initialisers and
 * MesherParameterTable(), which the ParaView XML and odtmesh follow).
 *
 * @warning Setters do not clamp: a value outside its range makes RequestData
 * fail with an error naming the property.
 *
 * @warning Bad input (with SurfaceRepair Off: an open, non-manifold or
 * self-intersecting surface; with Auto or Wrap: one enclosing no volume;
 * empty input, non-finite coordinates, a point id out of range, coordinates
 * too far from the origin for their size, a domain thinner than the sampling can
 * resolve, a run above MaximumMemory, a missing or invalid density array, a
 * density grid that does not overlap the domain, TetGen failures) gives a
 * vtkErrorMacro message and an empty output; it never throws into the host
 * application, and TetGen runs in a child process (odtTetGenCall.h), so its
 * crashes and endless loops cannot take the host down. A mesh with a flat
 * or inverted tetrahedron in the output's coordinates (exact test) is never
 * returned.
 *
 * @warning Long runs report progress and stop at the next iteration when
 * AbortExecute is set, returning the (valid) mesh reached so far, or no
 * output with the warning "Aborted while sampling the interior points: no
 * output." before the first iteration; the flag is cleared when an
 * execution starts.
 *
 * @warning With QualityImprovement (the default) the output is in general no
 * longer a Delaunay triangulation of its points (field data `Delaunay`).
 *
 * @sa
 * vtkODTSurfaceRemesher (the boundary remeshing on its own),
 * vtkODTSizingField (a density grid for input 1),
 * vtkODTMeshOptimizer (the optimiser on an existing mesh),
 * vtkODTMeshWriter (output 0 and 2 in FEM formats),
 * vtkDelaunay3D, vtkMeshQuality;
 * docs/algorithm.md, docs/testing.md
 */
#ifndef vtkODTMesher_h
#define vtkODTMesher_h

#include "vtkFiltersODTModule.h" // for export macro, VTK_ABI_NAMESPACE_BEGIN
#include "vtkUnstructuredGridAlgorithm.h"

namespace odt
{
struct MesherParameters;
}

VTK_ABI_NAMESPACE_BEGIN
class VTKFILTERSODT_EXPORT vtkODTMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkODTMesher* New();
  vtkTypeMacro(vtkODTMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Under MPI: the request's status kept in step over the ranks
  /// (odtParallel.h); otherwise the superclass's.
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  using Superclass::ProcessRequest;

  ///@{
  /**
   * Number of interior (free) points sampled inside the surface with
   * probability proportional to ρ: the mesh size when TargetEdgeLength is 0
   * (odtSizeControl.h). 0 gives the constrained Delaunay
   * tetrahedralisation of the boundary alone. Default 1000, range
   * [0, VTK_INT_MAX].
   */
  vtkSetMacro(NumberOfInteriorPoints, int);
  vtkGetMacro(NumberOfInteriorPoints, int);
  ///@}

  ///@{
  /**
   * Absolute size instead of NumberOfInteriorPoints: the edge length where
   * the density is largest (everywhere for a uniform density), in the
   * input's units; the interior point count follows from the domain's
   * volume and the density (odtSizeControl.h), and with RemeshBoundary the
   * boundary edges get the same length. 0 (default) uses
   * NumberOfInteriorPoints. Range [0, ∞).
   */
  vtkSetMacro(TargetEdgeLength, double);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Largest edge length wanted, in the input's units: caps the (local mean)
   * size where the density is low (the density is raised to the value whose
   * edge length is this). With NumberOfInteriorPoints, a cap that needs more
   * points than asked raises the count (with a warning). 0 (default): no
   * cap. Range [0, ∞).
   */
  vtkSetMacro(MaximumEdgeLength, double);
  vtkGetMacro(MaximumEdgeLength, double);
  ///@}

  ///@{
  /**
   * Maximum number of iterations of the local phase (L-BFGS, or AVV; each
   * one re-triangulates). 0 keeps the random initial points (LBFGS, AVV).
   * Default 200, range [0, ∞).
   */
  vtkSetMacro(MaxIterations, int);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /**
   * Relative gradient tolerance: L-BFGS stops when ‖∇E‖ ≤ GradientTolerance ×
   * ‖∇E(X⁽⁰⁾)‖, the gradient norm of the initial random points. Being
   * relative, it does not depend on the units or the density scale.
   * Default 1e-3, range [0, 1].
   */
  vtkSetMacro(GradientTolerance, double);
  vtkGetMacro(GradientTolerance, double);
  ///@}

  ///@{
  /**
   * Seed of the random sampling of the interior points. The same seed gives
   * the same mesh. Default 0, range [0, VTK_INT_MAX].
   */
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /**
   * Gradation bound of the density's sizes: the edge length the density asks
   * (h ∝ ρ^(-1/5)) may grow by at most this much per unit length away from
   * small sizes, so that neighbouring edges differ by a factor of about
   * 1 + DensityGradation at most (Gmsh's and CGAL's sizing fields bound
   * theirs the same way). Where the density falls faster, it is raised: the
   * paper's Figure 8 density falls by 1e-9 from the centre of the cube to
   * its faces, and without the bound the boundary gets 49 vertices around
   * a fine interior (mean radius ratio 0.845, 14.9° slivers). With
   * NumberOfInteriorPoints the count is kept (the smallest edge grows a
   * little); with TargetEdgeLength the count grows. Scale-free (a length per
   * length). 0 uses the density as given. Default 0.4, range [0, ∞).
   */
  vtkSetMacro(DensityGradation, double);
  vtkGetMacro(DensityGradation, double);
  ///@}

  ///@{
  /**
   * Lower bound of the density, relative to the maximum of the density grid:
   * interpolated values below DensityFloor × max(ρ) are raised to it (cubic
   * B-splines can undershoot, and ρ must stay positive). Default 1e-6, range
   * [1e-12, 1].
   */
  vtkSetMacro(DensityFloor, double);
  vtkGetMacro(DensityFloor, double);
  ///@}

  ///@{
  /**
   * Number of L-BFGS correction pairs kept (the memory m of L-BFGS).
   * Default 7, range [1, 100].
   */
  vtkSetMacro(LBFGSMemory, int);
  vtkGetMacro(LBFGSMemory, int);
  ///@}

  ///@{
  /**
   * Threads of the energy, its gradient and the triangulation tests; 0 uses
   * all cores. The mesh and the convergence history do not depend on it.
   * Default 0, range [0, 1024].
   */
  vtkSetMacro(NumberOfThreads, int);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// The optimisers.
  enum OptimizerType
  {
    AVV = 0,
    LBFGS = 1,
    GLOBAL_ODT = 2
  };

  ///@{
  /**
   * The optimiser of the interior vertices: GLOBAL_ODT (default: L-BFGS,
   * then simulated-annealing rounds of perturbation + short L-BFGS runs,
   * paper Algorithm 2), LBFGS (local L-BFGS only, Algorithm 1) or AVV (the
   * averaged-Voronoi-vertex iteration of Alliez et al. 2005, the classical
   * baseline); odtMesher.h has the exact algorithms. Range [AVV, GLOBAL_ODT].
   */
  vtkSetMacro(Optimizer, int);
  vtkGetMacro(Optimizer, int);
  void SetOptimizerToAVV() { this->SetOptimizer(AVV); }
  void SetOptimizerToLBFGS() { this->SetOptimizer(LBFGS); }
  void SetOptimizerToGlobalODT() { this->SetOptimizer(GLOBAL_ODT); }
  ///@}

  ///@{
  /**
   * GLOBAL_ODT: number of annealing rounds (the paper's M). Default 20,
   * range [0, ∞).
   */
  vtkSetMacro(GlobalRounds, int);
  vtkGetMacro(GlobalRounds, int);
  ///@}

  ///@{
  /**
   * GLOBAL_ODT: L-BFGS iterations in each round. Default 20, range [1, ∞).
   */
  vtkSetMacro(IterationsPerRound, int);
  vtkGetMacro(IterationsPerRound, int);
  ///@}

  ///@{
  /**
   * GLOBAL_ODT: L-BFGS iterations after the last round, from the best state
   * seen. Default 30, range [0, ∞).
   */
  vtkSetMacro(FinalIterations, int);
  vtkGetMacro(FinalIterations, int);
  ///@}

  ///@{
  /**
   * GLOBAL_ODT: largest random move of a vertex in a round, as a fraction of
   * the mean length of its edges. Default 0.2, range (0, 1].
   */
  vtkSetMacro(PerturbationScale, double);
  vtkGetMacro(PerturbationScale, double);
  ///@}

  ///@{
  /**
   * GLOBAL_ODT: initial annealing temperature, relative to the energy E₀ of
   * the first local minimum: a round ending at E* > E is accepted with
   * probability exp((E − E*)/(Temperature·E₀)). Relative, so the same value
   * behaves the same at any scale. Default 2.5e-7 (the paper's T = 1e-4 at
   * its E ≈ 403), range [0, ∞).
   */
  vtkSetMacro(Temperature, double);
  vtkGetMacro(Temperature, double);
  ///@}

  ///@{
  /**
   * GLOBAL_ODT: the temperature is multiplied by this after a rejected round.
   * Default 0.9, range (0, 1].
   */
  vtkSetMacro(CoolingFactor, double);
  vtkGetMacro(CoolingFactor, double);
  ///@}

  ///@{
  /**
   * Run the sliver perturbation post-process after the optimiser (Tournois,
   * Srinivasan, Alliez 2009; see odtSliverPerturbation.h): free vertices of
   * tets with a dihedral angle below SliverAngleBound are moved, in batches
   * re-triangulated together, until none is left or SliverRounds is spent.
   * The output stays the constrained Delaunay triangulation of its points;
   * boundary vertices never move. Default on.
   */
  vtkSetMacro(SliverPerturbation, bool);
  vtkGetMacro(SliverPerturbation, bool);
  vtkBooleanMacro(SliverPerturbation, bool);
  ///@}

  ///@{
  /**
   * Dihedral-angle bound of the sliver perturbation, in degrees; also the
   * threshold of the `Sliver` cell array and `SliversBelowBound`. Default 15
   * (the paper also uses 20), range (0, 60].
   */
  vtkSetMacro(SliverAngleBound, double);
  vtkGetMacro(SliverAngleBound, double);
  ///@}

  ///@{
  /**
   * Round budget of the sliver perturbation (each round at most two
   * triangulations), so it always terminates. Default 60, range [0, ∞).
   */
  vtkSetMacro(SliverRounds, int);
  vtkGetMacro(SliverRounds, int);
  ///@}

  ///@{
  /**
   * Run the mesh-improvement stage after the optimiser and the sliver
   * perturbation (odtImproveMesh.h, after Klingner & Shewchuk's Stellar):
   * the tets with a dihedral angle outside [MinimumDihedralTarget,
   * MaximumDihedralTarget] are improved by edge and multi-face removal,
   * optimisation-based smoothing, contraction and vertex insertion, each
   * kept only if the worst tet of its cavity gets better; an ODT relaxation
   * then moves free vertices towards their star's energy minimum where the
   * targets allow. The output is then no longer Delaunay in general (field
   * data `Delaunay`), and may have a few points more or fewer
   * (`InsertedPoints`, `RemovedPoints`). Default on.
   */
  vtkSetMacro(QualityImprovement, bool);
  vtkGetMacro(QualityImprovement, bool);
  vtkBooleanMacro(QualityImprovement, bool);
  ///@}

  ///@{
  /**
   * The smallest dihedral angle the improvement aims at, degrees. Default 30,
   * range (0, 70] (the regular tetrahedron has 70.53°).
   */
  vtkSetMacro(MinimumDihedralTarget, double);
  vtkGetMacro(MinimumDihedralTarget, double);
  ///@}

  ///@{
  /**
   * The largest dihedral angle the improvement aims at, degrees. Default
   * 135, range (90, 180).
   */
  vtkSetMacro(MaximumDihedralTarget, double);
  vtkGetMacro(MaximumDihedralTarget, double);
  ///@}

  ///@{
  /**
   * Passes of the improvement per objective (the minimum sine, then the
   * max-angle-aware biased minimum sine); it stops earlier when nothing is
   * left outside the targets or a pass changes nothing. Default 8, range
   * [0, ∞).
   */
  vtkSetMacro(ImprovementPasses, int);
  vtkGetMacro(ImprovementPasses, int);
  ///@}

  ///@{
  /**
   * With RemeshBoundary, let the improvement slide boundary vertices inside
   * their flat face or along their straight feature curve (the boundary's
   * shape is kept, its triangles follow the vertices; the remesher's
   * corners never move). Without RemeshBoundary the input triangles are
   * kept and this has no effect. Default on.
   */
  vtkSetMacro(BoundaryVertexSliding, bool);
  vtkGetMacro(BoundaryVertexSliding, bool);
  vtkBooleanMacro(BoundaryVertexSliding, bool);
  ///@}

  ///@{
  /**
   * Remesh the boundary first (Algorithm 1 step 1, vtkODTSurfaceRemesher's
   * method): the input surface is replaced by near-equilateral triangles
   * whose size follows ρ_s (the grid's `SurfaceDensity` array when it has
   * one, else ρ^(4/5)), sharp edges (FeatureAngle) kept exactly; the volume
   * mesh then keeps that boundary fixed, and its triangles are the boundary
   * of the output. Raw CAD or scan surfaces have thin triangles that
   * otherwise end up in slivers. Default true; false keeps the input's
   * vertices and triangles exactly as the boundary of the output.
   */
  vtkSetMacro(RemeshBoundary, bool);
  vtkGetMacro(RemeshBoundary, bool);
  vtkBooleanMacro(RemeshBoundary, bool);
  ///@}

  ///@{
  /**
   * Repair of a broken input surface (open, non-manifold, self-intersecting,
   * crossing shells, a soup; odtRepairSurface.h), before it is checked:
   * SURFACE_REPAIR_OFF (0) refuses a broken surface with an error;
   * SURFACE_REPAIR_AUTO (1, default) leaves a valid surface untouched (the
   * same mesh, bit for bit, as Off) and repairs a broken one (locally:
   * stitch, fill holes, split non-manifold vertices; else by alpha
   * wrapping) with a warning saying what was done; SURFACE_REPAIR_WRAP (2)
   * always rebuilds the boundary by alpha wrapping. The field data
   * SurfaceRepairs, HolesFilled, NonManifoldEdgesResolved,
   * IntersectionsResolved, FacesReoriented, FacesDiscarded and
   * SurfaceDistance say what was done. Range [0, 2].
   */
  enum SurfaceRepairModes
  {
    SURFACE_REPAIR_OFF = 0,
    SURFACE_REPAIR_AUTO = 1,
    SURFACE_REPAIR_WRAP = 2
  };
  vtkSetMacro(SurfaceRepair, int);
  vtkGetMacro(SurfaceRepair, int);
  ///@}

  ///@{
  /**
   * With RemeshBoundary: one size field for the boundary and the interior
   * (odtShapeSizing.h, issue 34): thin parts get an interior layer and
   * NumberOfInteriorPoints becomes a target the shape may exceed
   * (RequestedInteriorPoints, InteriorPointsReason). Default off while the
   * work is unfinished: off, the mesh is the one without it, bit for bit.
   * Not a ParaView property yet.
   */
  vtkSetMacro(ShapeSizing, vtkTypeBool);
  vtkGetMacro(ShapeSizing, vtkTypeBool);
  vtkBooleanMacro(ShapeSizing, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The largest distance allowed between the input and the repaired
   * boundary, as a fraction of the bounding-box diagonal (fTetWild's
   * envelope). Default 1e-3, range (0, 0.1].
   */
  vtkSetMacro(SurfaceTolerance, double);
  vtkGetMacro(SurfaceTolerance, double);
  ///@}

  ///@{
  /**
   * With RemeshBoundary: the number of boundary vertices. 0 (default)
   * matches NumberOfInteriorPoints (odt::MatchingSurfacePoints) or
   * TargetEdgeLength, so the boundary edges are as long as the interior
   * ones where they meet. Range
   * [0, VTK_INT_MAX]; values 1..3 are raised to 4.
   */
  vtkSetMacro(NumberOfSurfacePoints, int);
  vtkGetMacro(NumberOfSurfacePoints, int);
  ///@}

  ///@{
  /**
   * With RemeshBoundary: an input edge whose two triangles' normals differ
   * by more than this angle (degrees) is a sharp feature and is kept.
   * Default 60, range [0, 180].
   */
  vtkSetMacro(FeatureAngle, double);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Memory limit in MB: a run whose peak memory, estimated from the sizes
   * asked for (odtMemory.h), is larger is refused with an error before
   * anything is allocated. 0 (default) = the memory available when the run
   * starts. Range [0, ∞).
   */
  vtkSetMacro(MaximumMemory, double);
  vtkGetMacro(MaximumMemory, double);
  ///@}

  ///@{
  /**
   * Name of an input cell array of whole numbers (1 component, values from
   * 1 to VTK_INT_MAX) that tags the boundary: the `BoundaryId` of each face
   * of output 2 is the value on the input triangle it is (with
   * RemeshBoundary: on the input triangle closest to its centroid). Without
   * it, BoundaryId numbers the remesher's patches (faces between sharp
   * edges) from 1 with RemeshBoundary, else is 1. Default nullptr (none);
   * an empty name or "None" (ParaView's entry for no array) is none too. A
   * missing array or an invalid value is an error.
   */
  vtkSetStringMacro(BoundaryIdArray);
  vtkGetStringMacro(BoundaryIdArray);
  ///@}

  /**
   * Set the density grid (input port 1). Equivalent to
   * SetInputConnection(1, port).
   */
  void SetDensityConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }

#ifndef __VTK_WRAP__
  ///@{
  /**
   * All the parameters at once, as the core's parameter struct
   * (odtMesher.h): its member initialisers are this filter's defaults and
   * its table the properties' ranges. Values are not clamped: RequestData
   * refuses out-of-range values with an error (odt::MesherParameters::check).
   */
  void SetCoreParameters(const odt::MesherParameters& parameters);
  odt::MesherParameters GetCoreParameters();
  ///@}
#endif

protected:
  vtkODTMesher();
  ~vtkODTMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The defaults are odt::MesherParameters' (set by the constructor).
  int NumberOfInteriorPoints{};
  double TargetEdgeLength{};
  double MaximumEdgeLength{};
  int MaxIterations{};
  double GradientTolerance{};
  int RandomSeed{};
  double DensityGradation{};
  double DensityFloor{};
  int LBFGSMemory{};
  int NumberOfThreads{};
  int Optimizer{};
  int GlobalRounds{};
  int IterationsPerRound{};
  int FinalIterations{};
  double PerturbationScale{};
  double Temperature{};
  double CoolingFactor{};
  bool SliverPerturbation{};
  double SliverAngleBound{};
  int SliverRounds{};
  bool QualityImprovement{};
  double MinimumDihedralTarget{};
  double MaximumDihedralTarget{};
  int ImprovementPasses{};
  bool BoundaryVertexSliding{};
  bool RemeshBoundary{};
  int SurfaceRepair{};
  double SurfaceTolerance{};
  vtkTypeBool ShapeSizing{};
  int NumberOfSurfacePoints{};
  double FeatureAngle{};
  double MaximumMemory{};
  char* BoundaryIdArray = nullptr; ///< not a core parameter: the boundary output's tags

private:
  vtkODTMesher(const vtkODTMesher&) = delete;
  void operator=(const vtkODTMesher&) = delete;
};
VTK_ABI_NAMESPACE_END

#endif
