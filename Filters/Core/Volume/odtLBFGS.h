// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtLBFGS.h
 * @brief L-BFGS for the C0, piecewise-smooth ODT energy.
 *
 * The quasi-Newton part is LBFGS++'s (Debian liblbfgspp-dev): its compact
 * limited-memory BFGS matrix (LBFGSpp::BFGSMat, corrections and the H·g
 * product). The outer loop and the Armijo backtracking are ours, because the
 * ODT energy needs four things LBFGSpp::LBFGSSolver::minimize does not give:
 *  - trial points are projected into the domain (odtBoundaryGuard.h) before
 *    they are evaluated; the Armijo test uses the projected step, as in
 *    projected-gradient methods, and the BFGS correction the step taken;
 *  - the energy is only C0 across connectivity changes, so a failed line
 *    search is expected now and then: we restore the last accepted iterate,
 *    reset the L-BFGS memory and go on along steepest descent, instead of
 *    throwing away the run;
 *  - an observer sees every accepted iterate (progress bar, abort button,
 *    convergence history);
 *  - the first step after a (re)start is scaled to a length the caller gives
 *    (a fraction of the mean edge length), not to a unit step in coordinates.
 * Accepted iterates never increase the energy (Armijo condition).
 */
#ifndef odtLBFGS_h
#define odtLBFGS_h

#include "odtVisitor.h"

#include <Eigen/Core>

#include <functional>
#include <string>

namespace odt
{

/// Plain parameters of the L-BFGS stage, with their defaults.
struct LBFGSParameters
{
  /// Number of correction pairs kept (m). Default 7, range [1, 100].
  int memory = 7;
  /// Iteration budget. Default 200, range [0, ∞).
  int maxIterations = 200;
  /// Relative gradient tolerance: stop when ‖∇f‖ ≤ gradientTolerance ×
  /// reference, the reference being referenceGradientNorm if positive, else
  /// the gradient norm at the start point. Default 1e-3, range [0, ∞).
  double gradientTolerance = 1e-3;
  /// See gradientTolerance. Default 0 (the start point's gradient norm).
  double referenceGradientNorm = 0.0;
  /// Largest displacement of any variable on the first step after a
  /// (re)start, in the units of x. Default 0.01, range (0, ∞).
  double initialStepLength = 0.01;
  /// Trial points per line search before the memory is reset. Default 20.
  int maxLineSearch = 20;
  /// Armijo sufficient-decrease constant. Default 1e-4, range (0, 0.5).
  double armijo = 1e-4;

  /// Empty when the parameters are usable, else the reason.
  std::string check() const;
};

struct LBFGSIterate
{
  int iteration = 0; ///< 0 is the start point
  double energy = 0.0;
  double gradientNorm = 0.0;
  int evaluations = 0; ///< objective evaluations in this iteration
  bool memoryReset = false;
};

struct LBFGSOutcome
{
  StopReason reason = StopReason::Failed;
  int iterations = 0;
  double energy = 0.0;
  double gradientNorm = 0.0;
  int memoryResets = 0;
  double startGradientNorm = 0.0;
  double startEnergy = 0.0;
};

using Objective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& grad)>;
/// Makes a trial point `to`, reached from the accepted iterate `from`,
/// feasible in place; must be the identity for small enough steps.
using Projection = std::function<void(const Eigen::VectorXd& from, Eigen::VectorXd& to)>;
/// Called on the start point and on every accepted iterate (x, energy and
/// gradient are those of the objective's most recent evaluation); return
/// false to stop.
using IterateObserver = std::function<bool(const LBFGSIterate&)>;

/// Minimise `f` from `x` (overwritten with the last accepted iterate).
LBFGSOutcome MinimizeLBFGS(const Objective& f, Eigen::VectorXd& x, const LBFGSParameters& parameters,
  const IterateObserver& observer, const Projection& projection = {});

} // namespace odt

#endif
