// SPDX-License-Identifier: BSD-3-Clause
#include "odtLBFGS.h"

#include <LBFGSpp/Param.h> // BFGSMat.h uses it without including it

#include <LBFGSpp/BFGSMat.h>

#include <cmath>
#include <stdexcept>

namespace odt
{

std::string LBFGSParameters::check() const
{
  if (this->memory < 1 || this->memory > 100)
  {
    return "L-BFGS memory must be in [1, 100]";
  }
  if (this->maxIterations < 0)
  {
    return "the iteration limit must be non-negative";
  }
  if (!(this->gradientTolerance >= 0.0) || !(this->referenceGradientNorm >= 0.0))
  {
    return "the gradient tolerance and its reference must be non-negative";
  }
  if (!(this->initialStepLength > 0.0) || !std::isfinite(this->initialStepLength))
  {
    return "the initial step length must be positive";
  }
  if (this->maxLineSearch < 1)
  {
    return "the line search needs at least one trial";
  }
  if (!(this->armijo > 0.0 && this->armijo < 0.5))
  {
    return "the Armijo constant must be in (0, 0.5)";
  }
  return {};
}

namespace
{
enum class LineSearchStatus
{
  Accepted,
  Failed
};

/// Armijo backtracking along the projected path x(t) = P(xp + t·d): accept
/// the first t (halving from `step`) with f(x(t)) ≤ f(xp) + c·∇f(xp)·(x(t) − xp).
LineSearchStatus ProjectedBacktracking(const Objective& f, const Projection& projection, const Eigen::VectorXd& xp,
  double fp, const Eigen::VectorXd& gp, const Eigen::VectorXd& d, double step, const LBFGSParameters& parameters,
  Eigen::VectorXd& x, double& fx, Eigen::VectorXd& g, int& evaluations)
{
  for (int trial = 0; trial < parameters.maxLineSearch; ++trial, step *= 0.5)
  {
    x = xp + step * d;
    if (projection)
    {
      projection(xp, x);
    }
    const double decrease = gp.dot(x - xp);
    if (!(decrease < 0.0))
    {
      continue; // the projection removed the descent part of the step
    }
    fx = f(x, g);
    ++evaluations;
    if (std::isfinite(fx) && fx <= fp + parameters.armijo * decrease)
    {
      return LineSearchStatus::Accepted;
    }
  }
  return LineSearchStatus::Failed;
}
}

LBFGSOutcome MinimizeLBFGS(const Objective& f, Eigen::VectorXd& x, const LBFGSParameters& parameters,
  const IterateObserver& observer, const Projection& projection)
{
  LBFGSOutcome outcome;
  const int n = static_cast<int>(x.size());
  LBFGSpp::BFGSMat<double> bfgs;
  bfgs.reset(n, parameters.memory);

  int evaluations = 1;
  Eigen::VectorXd grad(n), xPrev(n), gradPrev(n), direction(n), xTrial(n), gradTrial(n);
  double energy = f(x, grad);
  double gradNorm = grad.norm();
  outcome.energy = outcome.startEnergy = energy;
  outcome.gradientNorm = outcome.startGradientNorm = gradNorm;
  const double tolerance = parameters.gradientTolerance *
    (parameters.referenceGradientNorm > 0.0 ? parameters.referenceGradientNorm : gradNorm);
  if (!std::isfinite(energy))
  {
    outcome.reason = StopReason::Failed;
    return outcome;
  }
  if (observer && !observer(LBFGSIterate{ 0, energy, gradNorm, evaluations, false }))
  {
    outcome.reason = StopReason::Aborted;
    return outcome;
  }
  // After a (re)start: steepest descent, scaled so that the largest
  // coordinate change is initialStepLength.
  const auto restart = [&]() {
    bfgs.reset(n, parameters.memory);
    direction = -grad;
    const double largest = direction.lpNorm<Eigen::Infinity>();
    return largest > 0.0 ? parameters.initialStepLength / largest : 1.0;
  };
  double step = restart();
  bool justReset = true;

  int k = 0;
  while (true)
  {
    if (gradNorm <= tolerance || n == 0)
    {
      outcome.reason = StopReason::Converged;
      break;
    }
    if (k >= parameters.maxIterations)
    {
      outcome.reason = StopReason::IterationLimit;
      break;
    }
    int lineEvaluations = 0;
    double trialEnergy = energy;
    const LineSearchStatus status = ProjectedBacktracking(
      f, projection, x, energy, grad, direction, step, parameters, xTrial, trialEnergy, gradTrial, lineEvaluations);
    evaluations += lineEvaluations;
    if (status == LineSearchStatus::Failed)
    {
      // A kink of the C0 energy (a connectivity change) broke the quadratic
      // model. Re-evaluate the last accepted iterate (so that the
      // objective's state, e.g. its triangulation, matches x) and restart
      // along steepest descent with an empty memory. A failure right after
      // a reset means no descent is found along -grad either.
      energy = f(x, grad);
      ++evaluations;
      if (justReset)
      {
        outcome.reason = StopReason::Stalled;
        break;
      }
      ++outcome.memoryResets;
      step = restart();
      justReset = true;
      continue;
    }
    ++k;
    xPrev.swap(x);
    x.swap(xTrial);
    gradPrev.swap(grad);
    grad.swap(gradTrial);
    energy = trialEnergy;
    gradNorm = grad.norm();
    outcome.iterations = k;
    if (observer && !observer(LBFGSIterate{ k, energy, gradNorm, lineEvaluations, justReset }))
    {
      outcome.reason = StopReason::Aborted;
      break;
    }
    justReset = false;
    const Eigen::VectorXd s = x - xPrev, y = grad - gradPrev;
    // Keep only corrections with positive curvature (a kink can give s·y ≤ 0),
    // so the implied Hessian stays positive definite.
    if (s.dot(y) > 1e-12 * s.norm() * y.norm())
    {
      bfgs.add_correction(s, y);
    }
    if (bfgs.num_corrections() == 0)
    {
      step = restart(); // no curvature information yet: scaled steepest descent
      continue;
    }
    bfgs.apply_Hv(grad, -1.0, direction);
    step = 1.0;
    if (!(grad.dot(direction) < 0.0))
    {
      ++outcome.memoryResets;
      step = restart();
      justReset = true;
    }
  }
  outcome.energy = energy;
  outcome.gradientNorm = grad.norm();
  return outcome;
}

} // namespace odt
