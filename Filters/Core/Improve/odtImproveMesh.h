// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtImproveMesh.h
 * @brief The mesh-improvement stage that runs after ODT and sliver
 *        perturbation: every dihedral angle into [30°, 135°] where the
 *        operations can get there, the rest of the mesh left as ODT made it.
 *
 * After Stellar (Klingner & Shewchuk, "Aggressive tetrahedral mesh
 * improvement", IMR 2007), restricted to the tetrahedra outside the target:
 * a pass visits them worst first and, for each, tries in this order
 *  1. edge removal on its six edges and multi-face removal (the generalised
 *     2-3 flip) on its four faces (odtTopologicalMoves.h);
 *  2. smoothing of its vertices that may move (odtVertexSmoothing.h): the
 *     free ones, and with `boundaryVertexSliding` the boundary ones inside
 *     a flat patch or along a straight feature line (odtBoundarySliding.h);
 *  3. contraction of its edges, shortest first, onto a vertex that stays;
 *  4. insertion of a vertex into its neighbourhood (odtVertexInsertion.h);
 * and keeps the first operation whose cavity gets better: its sorted
 * qualities beat the old ones lexicographically (QualityProfile), and the
 * replacement tiles the cavity exactly (IsValidReplacement: exact
 * orientations, same boundary faces, no vertex lost). So the worst quality
 * of the mesh never decreases, the volume and the boundary faces are kept
 * (boundary triangles move with a sliding vertex but stay in their planes),
 * and the run is deterministic: no randomness, fixed visiting order.
 *
 * Two objectives, one after the other, as Stellar explains its two ranges:
 * the minimum sine first (raises the smallest angles), then the biased
 * minimum sine whose threshold is the target range itself
 * (QualityMeasure::ForTargets: ≥ sin θmin ⇔ every angle in [θmin, θmax]),
 * which pulls the largest angles down without giving back the smallest
 * ones below the worst tetrahedron left. Each objective gets at most
 * `passes` passes, and stops earlier when no tetrahedron is outside the
 * target or a pass made no progress (its worst quality up by less than
 * 1e-3 and fewer than 2% of the tetrahedra outside the target fixed:
 * where the boundary forbids the target, passes would otherwise go on
 * trading tetrahedra).
 *
 * After each objective's passes, the locked-sliver insertion (when
 * `lockedSliverAngle` > 0; the driver's stage runs it on its own after the
 * improvement, with no passes: odtImprovementStage.cxx): a tetrahedron
 * whose four vertices are on the boundary and which has a dihedral angle
 * below `lockedSliverAngle` can only be changed by flips and insertions, and
 * where its boundary edge's fan is split unevenly by boundary vertices (the
 * femur scan's 77.8° edge, split 14°, 12° and 51°), no single operation
 * improves it at once: an interior vertex that evens the fan first makes its
 * cavity worse. So a vertex is inserted whatever its cavity's quality,
 * started at the sliver's centroid and on the bisector of each of its
 * boundary edges, the region's tetrahedra below the threshold are then
 * improved worst first, and the start whose region ends best is kept if its
 * worst quality beats the region's before; otherwise nothing changes. The
 * worst quality of the mesh still never decreases.
 *
 * Then the ODT relaxation gives back what the operations cost ODT's
 * average shape: each free vertex moves towards the minimiser of the ODT
 * energy of its star (the zero of the gradient (4.6) for the current
 * connectivity), if that lowers the star's energy without pushing a
 * tetrahedron below the target or lowering the star's worst quality
 * (`relaxationSweeps` sweeps). Measured: the mean radius ratio of the
 * Table 1 cube ends at 0.906 against ODT's 0.901, the torus's at 0.862
 * against 0.861.
 *
 * Only the tetrahedra outside the target are worked on by the operations,
 * so ODT's average shape (and its energy, nearly) is kept; the output is no
 * longer a Delaunay triangulation in general (IsConstrainedDelaunay tells).
 */
#ifndef odtImproveMesh_h
#define odtImproveMesh_h

#include "odtDensity.h"
#include "odtParameters.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include <string>
#include <vector>

namespace odt
{

/**
 * The stage's parameters, with their defaults (the member initialisers);
 * the ranges of the user-visible ones are in ImproveParameterTable(), which
 * check() enforces.
 */
struct ImproveParameters
{
  /// The smallest dihedral angle aimed at, degrees. Default 30, range
  /// (0, 70] (the regular tetrahedron has 70.53°).
  double minimumDihedralTarget = 30.0;
  /// The largest dihedral angle aimed at, degrees. Default 135, range
  /// (90, 180).
  double maximumDihedralTarget = 135.0;
  /// Passes per objective (see the file comment). Default 8, range [0, ∞).
  int passes = 8;
  /// Let boundary vertices slide inside flat patches and along straight
  /// feature lines. Default false: the boundary triangles are kept exactly
  /// (vtkODTMesher turns it on when it remeshed the boundary).
  bool boundaryVertexSliding = false;
  /// Boundary vertices that never slide, whatever their classification
  /// (the pipeline lists the remesher's corners, which it writes back as the
  /// input's coordinates). Default none.
  std::vector<int> fixedVertices;
  /// Tetrahedra whose four vertices are on the boundary ("locked": no
  /// vertex of theirs may move) with a dihedral angle below this get the
  /// locked-sliver insertion (see the file comment), degrees. Default 15
  /// (the driver's stage sets the mesher's sliver bound); 0: none (the
  /// pipeline's choice when the input triangles are kept).
  double lockedSliverAngle = 15.0;
  /// Sweeps of the ODT relaxation over the free vertices after the two
  /// objectives (see the file comment). Default 3, range [0, ∞); 0: none.
  int relaxationSweeps = 3;
  /// The run stops after the pass that leaves the mean radius ratio below
  /// this (ImproveOutcome::belowMeanFloor). The improvement stage sets the
  /// mean before it less MaximumMeanRadiusRatioLoss and
  /// RelaxationMeanRecovery: a result that far below is undone anyway, so
  /// the passes after it were spent for nothing (a kept 12-triangle box at
  /// 1000 points: 15 passes, 22 s, the mean 0.72 → 0.42, then undone).
  /// Default 0, range [0, 1]: never.
  double meanRadiusRatioFloor = 0.0;
  /// The operations (all on by default; for experiments and tests).
  bool topological = true;
  bool smoothing = true;
  bool contraction = true;
  bool insertion = true;

  /// Empty when usable, else the reason.
  std::string check() const;
};

/// The user-visible parameters of ImproveParameters: properties, ranges,
/// help (odtParameters.h); MesherParameterTable() includes them.
const ParameterTable<ImproveParameters>& ImproveParameterTable();

/// The largest fall of the mean radius ratio the driver's improvement stage
/// lets the improvement take (odtImprovementStage.cxx). The improvement
/// maximises the smallest dihedral angle; where the boundary forbids the
/// targets (thin boundary triangles of a raw CAD export, the femur's pinned
/// corners) its moves trade the mean shape for the worst angle: on a kept
/// boundary, the mean radius ratio of Data/cad_cylinder.vtp fell from 0.59
/// to 0.31 with needle tetrahedra; on the femur's remeshed boundary it fell
/// by 0.016-0.019 at the [30°, 135°] targets but by at most 0.003 at the
/// sliver bound.
constexpr double MaximumMeanRadiusRatioLoss = 0.01;
/// How far below that the passes may leave the mean and the ODT relaxation
/// after them still bring it back (it has raised the mean by at most 0.02
/// on the default-settings corpus): the improvement stage's floor for
/// ImproveParameters::meanRadiusRatioFloor is the mean before less both.
constexpr double RelaxationMeanRecovery = 0.05;

/// `parameters` with the dihedral targets widened to the sliver bound
/// [bound, 180° − bound] (never narrowed): the stage's second run, which
/// touches only the tets the bound calls slivers.
ImproveParameters WithTargetsAtSliverBound(const ImproveParameters& parameters, double bound);

/// One row per pass.
struct ImprovePassRecord
{
  int pass = 0;      ///< counted over both objectives, from 1
  int objective = 0; ///< 0: minimum sine, 1: biased minimum sine, 2: ODT relaxation
  double worstQuality = 0.0; ///< in the pass's objective, after the pass
  double minDihedral = 0.0;  ///< degrees, after the pass
  double maxDihedral = 0.0;
  int outside = 0;    ///< tetrahedra outside the target range after the pass
  int operations = 0; ///< operations kept in the pass
  double meanRadiusRatio = 0.0; ///< after the pass
};

struct ImproveOutcome
{
  /// Converged: nothing outside the target; Stalled: the last objective's
  /// last pass made no progress; IterationLimit: the passes are spent.
  StopReason reason = StopReason::Converged;
  /// Set (with StopReason::Failed, the mesh untouched) when the input is not
  /// a valid mesh: a face shared by three tetrahedra, a flat one, ...
  std::string error;
  int passes = 0;
  int edgeRemovals = 0;
  int faceRemovals = 0;
  int smoothings = 0;         ///< free vertices moved
  int boundarySmoothings = 0; ///< boundary vertices slid
  int contractions = 0;
  int insertions = 0;
  int relaxationMoves = 0;    ///< vertices moved by the ODT relaxation
  /// The run stopped because a pass left the mean radius ratio below
  /// ImproveParameters::meanRadiusRatioFloor.
  bool belowMeanFloor = false;
  /// Locked slivers whose neighbourhood the locked-sliver insertion changed
  /// (its vertices are counted in `insertions` too).
  int lockedInsertions = 0;
  int outsideBefore = 0; ///< tetrahedra outside the target range at the start
  int outsideAfter = 0;
  double minDihedralBefore = 0.0, maxDihedralBefore = 0.0;
  double minDihedralAfter = 0.0, maxDihedralAfter = 0.0;
  std::vector<ImprovePassRecord> history;
  double seconds = 0.0;
  /// Set by the driver's improvement stage (odtImprovementStage.cxx) when
  /// the mean radius ratio fell by more than MaximumMeanRadiusRatioLoss at
  /// the user's targets and the improvement was run again with the targets
  /// widened to the sliver bound [b, 180° − b]; this outcome is that run's.
  bool narrowed = false;
  /// Set by the driver's improvement stage, which runs the locked-sliver
  /// insertion on its own after the improvement, when the insertion
  /// lowered the mean radius ratio below the one before the improvement by
  /// more than MaximumMeanRadiusRatioLoss and its changes were dropped.
  bool withoutLockedInsertion = false;
  /// Set by the driver's improvement stage when it put the mesh back as it
  /// was before the improvement, because the mean radius ratio fell by more
  /// than MaximumMeanRadiusRatioLoss (at the sliver bound too, when
  /// `narrowed`).
  bool reverted = false;
  double meanRadiusRatioBefore = 0.0, meanRadiusRatioAfter = 0.0;

  int Operations() const
  {
    return this->edgeRemovals + this->faceRemovals + this->smoothings + this->boundarySmoothings +
      this->contractions + this->insertions;
  }
};

/**
 * Improves `mesh` in place (normalised coordinates; positive tetrahedra;
 * boundary vertices first, as GenerateMesh leaves it). Boundary vertices keep
 * their indices; free vertices may be added, removed and renumbered.
 * `density` (ρ per point) is rebuilt for the new numbering, from `rho` where
 * a vertex is new or moved. `visitor` (may be null) gets the progress (the
 * passes over their budget) and is polled every few hundred operations
 * (ShouldAbort: StopReason::Aborted, the mesh valid and as improved as it
 * got). `interfaces`: interior faces constrained as the boundary faces are
 * (the region interfaces of the mesh optimiser, odtOptimizeMesh.h): no
 * operation removes them; their vertices must be boundary vertices (index
 * < numberOfBoundaryPoints), so that none moves.
 */
ImproveOutcome ImproveMesh(TetMesh& mesh, std::vector<double>& density, const DensityField& rho,
  const ImproveParameters& parameters, Visitor* visitor = nullptr, const std::vector<Triangle>& interfaces = {});

/// Whether every face shared by two tetrahedra is locally Delaunay (the
/// opposite vertex of the one tetrahedron is not strictly inside the
/// other's circumsphere, decided exactly): true for the constrained Delaunay
/// triangulation TetGen returns. The faces in `interfaces` (constrained
/// interior faces) are not asked to be.
bool IsConstrainedDelaunay(const TetMesh& mesh, const std::vector<Triangle>& interfaces = {});

/// Tetrahedra with a dihedral angle below minDegrees or above maxDegrees.
int CountOutsideDihedralRange(const TetMesh& mesh, double minDegrees, double maxDegrees);

} // namespace odt

#endif
