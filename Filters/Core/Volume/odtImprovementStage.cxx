// SPDX-License-Identifier: BSD-3-Clause
#include "odtEnergy.h"
#include "odtImproveMesh.h"
#include "odtStages.h"

namespace odt
{

StageOutcome ImprovementStage::Run(OptimizationState& state, const StageOutcome& previous)
{
  StageVisitor progress(state, this->PlannedIterations());
  ImproveOutcome o =
    ImproveMesh(state.Mesh, state.PointDensity, state.Density, state.Parameters.improvement, &progress);
  StageOutcome outcome = previous;
  outcome.reason = o.reason;
  outcome.iterations = o.passes;
  outcome.energy = MeshEnergy(state.Mesh.points, state.Mesh.tets, state.PointDensity);
  state.Result.improvement = std::move(o);
  return outcome;
}

} // namespace odt
