// SPDX-License-Identifier: BSD-3-Clause
#include "odtEnergy.h"
#include "odtImproveMesh.h"
#include "odtQuality.h"
#include "odtStages.h"

#include <algorithm>

namespace odt
{

void ImprovementStage::InsertAtLockedSlivers(OptimizationState& state, const ImproveParameters& targets,
  double lockedAngle, double meanBefore, ImproveOutcome& o)
{
  if (SummarizeQuality(state.Mesh, lockedAngle).lockedSlivers == 0)
  {
    return;
  }
  StageVisitor progress(state, this->PlannedIterations());
  const TetMesh improved = state.Mesh;
  const std::vector<double> density = state.PointDensity;
  // No passes and no relaxation: the improvement has done its work, and
  // passes over a hostile mesh's thousands of slivers cost another run; only
  // the insertion and the repair of what it changes, at the sliver bound.
  ImproveParameters only = WithTargetsAtSliverBound(targets, lockedAngle);
  only.lockedSliverAngle = lockedAngle;
  only.passes = 0;
  only.relaxationSweeps = 0;
  const ImproveOutcome l =
    ImproveMesh(state.Mesh, state.PointDensity, state.Density, only, &progress, state.Boundary.triangles);
  const QualitySummary after = SummarizeQuality(state.Mesh);
  if (!l.error.empty() || l.reason == StopReason::Aborted ||
    after.meanRadiusRatio < meanBefore - MaximumMeanRadiusRatioLoss)
  {
    // Its vertices next to the boundary make small tets, which can cost
    // the mean (the femur at 700 points): then the slivers stay.
    state.Mesh = improved;
    state.PointDensity = density;
    o.withoutLockedInsertion = l.error.empty() && l.reason != StopReason::Aborted;
    o.reason = l.reason == StopReason::Aborted ? StopReason::Aborted : o.reason;
    return;
  }
  o.lockedInsertions = l.lockedInsertions;
  o.insertions += l.insertions;
  o.edgeRemovals += l.edgeRemovals;
  o.faceRemovals += l.faceRemovals;
  o.smoothings += l.smoothings;
  o.boundarySmoothings += l.boundarySmoothings;
  o.contractions += l.contractions;
  // Against the targets the improvement ran with (the step's own are the
  // sliver bound's).
  o.outsideAfter =
    CountOutsideDihedralRange(state.Mesh, targets.minimumDihedralTarget, targets.maximumDihedralTarget);
  o.minDihedralAfter = after.minDihedral;
  o.maxDihedralAfter = after.maxDihedral;
  o.meanRadiusRatioAfter = after.meanRadiusRatio;
}

StageOutcome ImprovementStage::Run(OptimizationState& state, const StageOutcome& previous)
{
  StageVisitor progress(state, this->PlannedIterations());
  const TetMesh before = state.Mesh;
  const std::vector<double> densityBefore = state.PointDensity;
  const double meanBefore = SummarizeQuality(before).meanRadiusRatio;
  // Every constraining triangle of the run: the boundary's are the mesh's
  // boundary faces anyway; the interior ones are region interfaces.
  const std::vector<Triangle>& constraints = state.Boundary.triangles;
  // A run that ends below the mean before less MaximumMeanRadiusRatioLoss is
  // undone (tooCostly), so it stops once it is so far below that its
  // ODT relaxation could not bring it back: on the kept cube the passes
  // stay 0.007 below and the relaxation ends 0.0015 above; it has raised
  // the mean by at most 0.02 (a kept 12-triangle box, whose passes fall
  // 0.1 below in the first pass and 0.3 below in all).
  const double meanFloor = std::max(0.0, meanBefore - MaximumMeanRadiusRatioLoss - RelaxationMeanRecovery);
  auto improve = [&](ImproveParameters parameters) {
    parameters.meanRadiusRatioFloor = meanFloor;
    ImproveOutcome o =
      ImproveMesh(state.Mesh, state.PointDensity, state.Density, parameters, &progress, constraints);
    o.meanRadiusRatioBefore = meanBefore;
    o.meanRadiusRatioAfter = SummarizeQuality(state.Mesh).meanRadiusRatio;
    return o;
  };
  auto restore = [&]() {
    state.Mesh = before;
    state.PointDensity = densityBefore;
  };
  auto tooCostly = [&](const ImproveOutcome& o) {
    return o.error.empty() && o.reason != StopReason::Aborted &&
      o.meanRadiusRatioAfter < meanBefore - MaximumMeanRadiusRatioLoss;
  };
  // The locked-sliver insertion runs last, on its own (below); the runs
  // before it are the improvement without it.
  ImproveParameters full = state.Parameters.improvement;
  const double lockedAngle = full.lockedSliverAngle > 0.0 ? state.Parameters.sliverAngleBound : 0.0;
  full.lockedSliverAngle = 0.0;
  ImproveOutcome o = improve(full);
  // Too costly at the user's targets: the slivers alone are still worth
  // removing, so the improvement runs again from the same mesh with the
  // targets at the sliver bound, where it touches only the tets the bound
  // calls slivers (when the user's targets are not already that wide).
  const ImproveParameters narrow = WithTargetsAtSliverBound(full, state.Parameters.sliverAngleBound);
  const bool canNarrow = narrow.minimumDihedralTarget != full.minimumDihedralTarget ||
    narrow.maximumDihedralTarget != full.maximumDihedralTarget;
  if (tooCostly(o) && canNarrow)
  {
    restore();
    o = improve(narrow);
    o.narrowed = true;
  }
  if (tooCostly(o))
  {
    restore();
    o.reverted = true;
  }
  if (lockedAngle > 0.0 && !o.reverted && o.error.empty() && o.reason != StopReason::Aborted)
  {
    this->InsertAtLockedSlivers(state, o.narrowed ? narrow : full, lockedAngle, meanBefore, o);
  }
  StageOutcome outcome = previous;
  outcome.reason = o.reason;
  outcome.iterations = o.passes;
  outcome.energy = MeshEnergy(state.Mesh.points, state.Mesh.tets, state.PointDensity);
  state.Result.improvement = std::move(o);
  return outcome;
}

} // namespace odt
