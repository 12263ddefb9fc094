// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtStages.h
 * @brief The stages of the volume mesher, as small policies that one driver
 *        (odtMesher.cxx) runs in sequence on a shared OptimizationState.
 *
 * A stage reads its parameters from MesherParameters, acts on the state,
 * reports through the state's visitor and returns why it stopped (the shape
 * of CGAL Mesh_3's Mesh_global_optimizer with its move policies and
 * Sliver_perturber). Two kinds:
 *  - vertex stages move the free vertices X on the energy's triangulation:
 *    LocalODTStage (paper Algorithm 1), AnnealingStage (the rounds of
 *    Algorithm 2), AVVStage (the baseline);
 *  - mesh stages work on the frozen mesh (OptimizationState::Mesh) after
 *    them: SliverPerturbationStage, ImprovementStage.
 * A new stage is one more class here, one .cxx next to the others, and one
 * line in the driver's stage list (BuildStages in odtMesher.cxx).
 */
#ifndef odtStages_h
#define odtStages_h

#include "odtOptimizationState.h"
#include "odtVisitor.h"

#include <Eigen/Core>

#include <algorithm>

namespace odt
{

/// What a stage reports back to the driver.
struct StageOutcome
{
  StopReason reason = StopReason::Failed;
  int iterations = 0;
  /// Energy and gradient norm at the stage's end state.
  double energy = 0.0;
  double gradientNorm = 0.0;
};

class Stage
{
public:
  virtual ~Stage() = default;
  /// Shown as the progress text and in MesherResult::stages.
  virtual const char* Name() const = 0;
  /// Iterations (or rounds) the stage plans to run: its share of the
  /// progress bar.
  virtual int PlannedIterations() const = 0;
  /// Whether the stage works on the frozen mesh (after the vertex stages).
  virtual bool IsMeshStage() const { return false; }
  /// `previous`: the outcome of the stage before (the initial state's for
  /// the first one).
  virtual StageOutcome Run(OptimizationState& state, const StageOutcome& previous) = 0;
};

/**
 * Local ODT: L-BFGS on the energy of odtEnergy.h (paper Algorithm 1),
 * re-triangulating at every evaluation, trial points kept inside the domain.
 * `iterations` is its budget; its history rows get `round`.
 */
class LocalODTStage : public Stage
{
public:
  /// `plannedIterations`: the progress share (a run that usually converges
  /// plans less than its budget).
  LocalODTStage(const char* name, int iterations, int round, int plannedIterations)
    : StageName(name)
    , Iterations(iterations)
    , Round(round)
    , Planned(plannedIterations)
  {
  }
  const char* Name() const override { return this->StageName; }
  int PlannedIterations() const override { return this->Planned; }
  StageOutcome Run(OptimizationState& state, const StageOutcome& previous) override;

private:
  const char* StageName;
  int Iterations, Round, Planned;
};

/**
 * The rounds of global ODT (paper Algorithm 2) after a first local minimum:
 * every free vertex is moved along a random direction by up to
 * perturbationScale × the mean length of its edges, iterationsPerRound
 * L-BFGS iterations follow, and the round's result is accepted if its energy
 * E* is lower than the current E, or with probability exp((E − E*)/(T·E₀));
 * on rejection T ← coolingFactor·T. The temperature is relative to E₀, the
 * energy of the first local minimum, so the same settings behave the same at
 * any scale of the domain or the density (the paper's absolute T = 1e-4 at
 * E ≈ 403, its Figure 6 model, is T = 2.5e-7 here). The stage ends with X
 * at the best state seen; the driver's final LocalODTStage starts there
 * (without final iterations, or when aborted, the stage evaluates the
 * energy at the best state itself, so that the mesh is that state's).
 */
class AnnealingStage : public Stage
{
public:
  explicit AnnealingStage(const MesherParameters& parameters)
    : Rounds(parameters.globalRounds)
    , IterationsPerRound(parameters.iterationsPerRound)
    , FinalIterations(parameters.finalIterations)
  {
  }
  const char* Name() const override { return "global ODT (annealing)"; }
  int PlannedIterations() const override { return this->Rounds * this->IterationsPerRound; }
  StageOutcome Run(OptimizationState& state, const StageOutcome& previous) override;

private:
  int Rounds, IterationsPerRound, FinalIterations;
};

/**
 * AVV (Alliez et al. 2005): every free vertex moves to the ρ-weighted average
 * of its incident circumcentres, Σ|τ|_ρ c_τ / Σ|τ|_ρ with |τ|_ρ = |τ|·mean(ρ),
 * computed from the determinant form |τ|·c_τ (no division by |τ|); the same
 * stopping rule as L-BFGS (relative gradient norm or iteration limit).
 */
class AVVStage : public Stage
{
public:
  explicit AVVStage(int iterations)
    : Iterations(iterations)
  {
  }
  const char* Name() const override { return "AVV"; }
  int PlannedIterations() const override { return this->Iterations; }
  StageOutcome Run(OptimizationState& state, const StageOutcome& previous) override;

private:
  int Iterations;
};

/// Sliver perturbation (odtSliverPerturbation.h) on the frozen mesh.
/// Rounds the sliver perturbation usually takes (measured: 1, 16, 3 and 6
/// on the default runs of Data/cube_coarse, cube, lshape and torus, 15°
/// bound), for its share of the progress bar; its budget is SliverRounds.
constexpr int TypicalSliverRounds = 10;

class SliverPerturbationStage : public Stage
{
public:
  explicit SliverPerturbationStage(int rounds)
    : Rounds(rounds)
  {
  }
  const char* Name() const override { return "sliver perturbation"; }
  /// Its progress share: the rounds it usually takes, not its budget
  /// (TypicalSliverRounds).
  int PlannedIterations() const override { return std::min(this->Rounds, TypicalSliverRounds); }
  bool IsMeshStage() const override { return true; }
  StageOutcome Run(OptimizationState& state, const StageOutcome& previous) override;

private:
  int Rounds;
};

/**
 * Mesh improvement (odtImproveMesh.h) on the frozen mesh, after sliver
 * perturbation: flips, smoothing, insertion and contraction until every
 * dihedral angle is in the target range or the passes are spent. The output
 * is then no longer a Delaunay triangulation in general, and its energy is
 * the final mesh's (a little above the optimiser's).
 */
class ImprovementStage : public Stage
{
public:
  explicit ImprovementStage(const ImproveParameters& parameters)
    : Passes(parameters.passes)
  {
  }
  const char* Name() const override { return "mesh improvement"; }
  /// Two objectives of `passes` passes each; a pass costs about as much as
  /// a sliver-perturbation round (measured: 0.05-0.1 s at 50,000 tets).
  int PlannedIterations() const override { return 2 * this->Passes; }
  bool IsMeshStage() const override { return true; }
  StageOutcome Run(OptimizationState& state, const StageOutcome& previous) override;

private:
  /// The locked-sliver insertion (odtImproveMesh.h) after the improvement
  /// at `targets`, on its own: kept, its counts added to `o`, unless it
  /// lowers the mean radius ratio below `meanBefore` −
  /// MaximumMeanRadiusRatioLoss (then o.withoutLockedInsertion).
  void InsertAtLockedSlivers(OptimizationState& state, const ImproveParameters& targets, double lockedAngle,
    double meanBefore, ImproveOutcome& o);

  int Passes;
};

} // namespace odt

#endif
