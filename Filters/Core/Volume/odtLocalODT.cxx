// SPDX-License-Identifier: BSD-3-Clause
#include "odtStages.h"

namespace odt
{

StageOutcome LocalODTStage::Run(OptimizationState& state, const StageOutcome&)
{
  const LBFGSOutcome lbfgs = state.RunLBFGS(this->Iterations, this->Round, true);
  StageOutcome outcome;
  outcome.reason = lbfgs.reason;
  outcome.iterations = lbfgs.iterations;
  outcome.energy = lbfgs.energy;
  outcome.gradientNorm = lbfgs.gradientNorm;
  return outcome;
}

} // namespace odt
