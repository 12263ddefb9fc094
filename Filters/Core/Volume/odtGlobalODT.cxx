// SPDX-License-Identifier: BSD-3-Clause
#include "odtStages.h"

#include "odtConstants.h"

#include <cmath>

namespace odt
{

namespace
{

/// Each free vertex moves along a uniformly random direction by a uniform
/// fraction of perturbationScale × the mean length of its edges (measured
/// on the current triangulation), kept inside the domain.
Eigen::VectorXd Perturbed(OptimizationState& state)
{
  const std::vector<Vec3>& p = state.Energy.GetPoints();
  const int nb = state.NumberOfBoundaryPoints();
  std::vector<double> length(p.size(), 0.0);
  std::vector<int> count(p.size(), 0);
  for (const Tetrahedron& t : state.Energy.GetTets())
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        // Each interior edge is seen by several tets: the mean is over
        // (edge, tet) pairs, a mild weighting that needs no edge table.
        const double l = (p[t[i]] - p[t[j]]).norm();
        length[t[i]] += l;
        length[t[j]] += l;
        ++count[t[i]];
        ++count[t[j]];
      }
    }
  }
  Eigen::VectorXd moved = state.X;
  const Eigen::Index nf = state.X.size() / 3;
  for (Eigen::Index i = 0; i < nf; ++i)
  {
    const size_t v = nb + i;
    const Vec3 direction = RandomUnitVector(state.Rng);
    const double magnitude = state.Rng.Uniform() * state.Parameters.perturbationScale *
      (count[v] ? length[v] / count[v] : state.Spacing);
    moved.segment<3>(3 * i) += magnitude * direction;
  }
  state.Guard.Project(state.X, moved, state.Energy.GetThreadPool());
  return moved;
}

} // namespace

StageOutcome AnnealingStage::Run(OptimizationState& state, const StageOutcome& previous)
{
  const MesherParameters& P = state.Parameters;
  double energy = previous.energy;
  state.Result.localEnergy = energy;
  Eigen::VectorXd best = state.X;
  double bestEnergy = energy;
  Eigen::VectorXd current = state.X;
  const double referenceEnergy = energy;
  double temperature = P.temperature;
  int iterations = 0;
  bool aborted = false;
  for (int round = 1; round <= this->Rounds; ++round)
  {
    state.X = Perturbed(state);
    const size_t firstRow = state.Result.history.size();
    const LBFGSOutcome trial = state.RunLBFGS(this->IterationsPerRound, round, false);
    iterations += trial.iterations;
    if (trial.reason == StopReason::Failed)
    {
      state.X = current; // the perturbed state could not be triangulated
      continue;
    }
    if (trial.reason == StopReason::Aborted)
    {
      aborted = true;
      break;
    }
    // Acceptance is decided on the relative energy gap: scale free.
    const double gap = (energy - trial.energy) / referenceEnergy;
    const bool accept =
      trial.energy < energy || (temperature > 0.0 && std::exp(gap / temperature) > state.Rng.Uniform());
    for (size_t r = firstRow; r < state.Result.history.size(); ++r)
    {
      state.Result.history[r].accepted = accept;
    }
    if (accept)
    {
      current = state.X;
      energy = trial.energy;
      ++state.Result.acceptedRounds;
      if (energy < bestEnergy)
      {
        best = current;
        bestEnergy = energy;
      }
    }
    else
    {
      temperature *= P.coolingFactor;
      // The objective keeps the rejected state's triangulation; the next
      // perturbation only reads edge lengths from it, which are those of
      // a nearby local minimum: not worth a re-triangulation.
      state.X = current;
    }
  }
  // The final L-BFGS (the driver's next stage) starts from the best state;
  // it cannot end above it (monotone).
  state.X = best;
  StageOutcome outcome;
  outcome.iterations = iterations;
  aborted = aborted || state.Aborted();
  if (aborted || this->FinalIterations == 0)
  {
    Eigen::VectorXd grad;
    outcome.energy = state.Energy(state.X, grad);
    outcome.gradientNorm = grad.norm();
    outcome.reason = aborted ? StopReason::Aborted : StopReason::IterationLimit;
    return outcome;
  }
  outcome.energy = bestEnergy;
  outcome.reason = StopReason::IterationLimit;
  return outcome;
}

} // namespace odt
