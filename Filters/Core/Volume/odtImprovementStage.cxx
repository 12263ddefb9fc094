// SPDX-License-Identifier: BSD-3-Clause
#include "odtEnergy.h"
#include "odtImproveMesh.h"
#include "odtQuality.h"
#include "odtStages.h"

namespace odt
{

namespace
{
/// The improvement maximises the smallest dihedral angle; on a kept boundary
/// of thin triangles (a raw CAD export) the tets it makes next to them are
/// needles, whose dihedral angles are fine but whose radius ratio is near
/// 0: the mean radius ratio of Data/cad_cylinder.vtp fell from 0.59 to 0.31.
/// A fall of more than this puts the mesh back as it was before the stage.
constexpr double MaximumMeanRadiusRatioLoss = 0.02;
} // namespace

StageOutcome ImprovementStage::Run(OptimizationState& state, const StageOutcome& previous)
{
  StageVisitor progress(state, this->PlannedIterations());
  const TetMesh before = state.Mesh;
  const std::vector<double> densityBefore = state.PointDensity;
  const double meanBefore = SummarizeQuality(before).meanRadiusRatio;
  ImproveOutcome o =
    ImproveMesh(state.Mesh, state.PointDensity, state.Density, state.Parameters.improvement, &progress,
      // Every constraining triangle of the run: the boundary's are the mesh's
      // boundary faces anyway; the interior ones are region interfaces.
      state.Boundary.triangles);
  o.meanRadiusRatioBefore = meanBefore;
  o.meanRadiusRatioAfter = SummarizeQuality(state.Mesh).meanRadiusRatio;
  if (o.error.empty() && o.meanRadiusRatioAfter < meanBefore - MaximumMeanRadiusRatioLoss)
  {
    state.Mesh = before;
    state.PointDensity = densityBefore;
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
