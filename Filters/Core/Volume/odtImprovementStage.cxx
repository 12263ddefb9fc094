// SPDX-License-Identifier: BSD-3-Clause
#include "odtEnergy.h"
#include "odtImproveMesh.h"
#include "odtQuality.h"
#include "odtStages.h"

namespace odt
{

StageOutcome ImprovementStage::Run(OptimizationState& state, const StageOutcome& previous)
{
  StageVisitor progress(state, this->PlannedIterations());
  const TetMesh before = state.Mesh;
  const std::vector<double> densityBefore = state.PointDensity;
  const double meanBefore = SummarizeQuality(before).meanRadiusRatio;
  // Every constraining triangle of the run: the boundary's are the mesh's
  // boundary faces anyway; the interior ones are region interfaces.
  const std::vector<Triangle>& constraints = state.Boundary.triangles;
  auto improve = [&](const ImproveParameters& parameters) {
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
  const ImproveParameters& full = state.Parameters.improvement;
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
  StageOutcome outcome = previous;
  outcome.reason = o.reason;
  outcome.iterations = o.passes;
  outcome.energy = MeshEnergy(state.Mesh.points, state.Mesh.tets, state.PointDensity);
  state.Result.improvement = std::move(o);
  return outcome;
}

} // namespace odt
