// SPDX-License-Identifier: BSD-3-Clause
#include "odtStages.h"

#include "odtGeometry.h"

#include <cmath>

namespace odt
{

namespace
{

/// The AVV target of every free vertex: the ρ-weighted mean of its incident
/// circumcentres (the vertex itself when it has no incident volume).
Eigen::VectorXd AveragedVoronoiVertices(const OptimizationState& state)
{
  const std::vector<Vec3>& p = state.Energy.GetPoints();
  const std::vector<double>& rho = state.Energy.GetDensity();
  std::vector<Vec3> weighted(p.size(), Vec3::Zero());
  std::vector<double> mass(p.size(), 0.0);
  for (const Tetrahedron& t : state.Energy.GetTets())
  {
    const double vol = SignedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    const double meanRho = 0.25 * (rho[t[0]] + rho[t[1]] + rho[t[2]] + rho[t[3]]);
    // ρ̄|τ|·c_τ = ρ̄(|τ|·x0 + |τ|(c_τ − x0)), both from determinants.
    const Vec3 centre = vol * p[t[0]] + WeightedCircumcentreOffset(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    for (int v : t)
    {
      weighted[v] += meanRho * centre;
      mass[v] += meanRho * vol;
    }
  }
  Eigen::VectorXd next = state.X;
  const int nb = state.NumberOfBoundaryPoints();
  const Eigen::Index nf = state.X.size() / 3;
  for (Eigen::Index i = 0; i < nf; ++i)
  {
    const size_t v = nb + i;
    if (mass[v] > 0.0)
    {
      next.segment<3>(3 * i) = weighted[v] / mass[v];
    }
  }
  return next;
}

} // namespace

StageOutcome AVVStage::Run(OptimizationState& state, const StageOutcome&)
{
  StageOutcome outcome;
  Eigen::VectorXd grad;
  const int evaluationsBefore = state.Energy.GetNumberOfEvaluations();
  double energy = state.Energy(state.X, grad);
  if (!std::isfinite(energy))
  {
    outcome.reason = StopReason::Failed;
    return outcome;
  }
  state.ReferenceGradient = state.Result.initialGradientNorm = grad.norm();
  state.Result.initialEnergy = energy;
  state.Record(energy, grad.norm(), 0);
  const double tolerance = state.Parameters.gradientTolerance * state.ReferenceGradient;
  outcome.reason = StopReason::IterationLimit;
  for (int k = 0; k < this->Iterations; ++k)
  {
    if (grad.norm() <= tolerance)
    {
      outcome.reason = StopReason::Converged;
      break;
    }
    Eigen::VectorXd next = AveragedVoronoiVertices(state);
    state.Guard.Project(state.X, next, state.Energy.GetThreadPool());
    Eigen::VectorXd nextGrad;
    const double nextEnergy = state.Energy(next, nextGrad);
    if (!std::isfinite(nextEnergy))
    {
      state.Energy(state.X, grad); // restore the state of X
      outcome.reason = StopReason::Stalled;
      break;
    }
    state.X.swap(next);
    grad.swap(nextGrad);
    energy = nextEnergy;
    ++outcome.iterations;
    ++state.Iteration;
    state.Record(energy, grad.norm(), 0);
    if (state.AbsorbSteinerPoints())
    {
      energy = state.Energy(state.X, grad);
    }
    if (state.Aborted())
    {
      outcome.reason = StopReason::Aborted;
      break;
    }
  }
  state.Result.evaluations += state.Energy.GetNumberOfEvaluations() - evaluationsBefore;
  outcome.energy = energy;
  outcome.gradientNorm = grad.norm();
  return outcome;
}

} // namespace odt
