// SPDX-License-Identifier: BSD-3-Clause
#include "odtMesher.h"

#include "odtBoundaryGuard.h"
#include "odtEnergy.h"
#include "odtRandom.h"
#include "odtSampler.h"
#include "odtSliverPerturbation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

namespace odt
{

const char* ToString(Optimizer optimizer)
{
  switch (optimizer)
  {
    case Optimizer::AVV:
      return "AVV";
    case Optimizer::LBFGS:
      return "LBFGS";
    case Optimizer::GlobalODT:
      return "GlobalODT";
  }
  return "unknown";
}

std::string MesherParameters::check() const
{
  if (this->numberOfInteriorPoints < 0)
  {
    return "the number of interior points must be non-negative";
  }
  if (this->maxIterations < 0)
  {
    return "the iteration limit must be non-negative";
  }
  if (!(this->gradientTolerance >= 0.0 && this->gradientTolerance <= 1.0))
  {
    return "the relative gradient tolerance must be in [0, 1]";
  }
  if (this->lbfgsMemory < 1 || this->lbfgsMemory > 100)
  {
    return "the L-BFGS memory must be in [1, 100]";
  }
  if (!(this->initialStepFraction > 0.0 && this->initialStepFraction <= 1.0))
  {
    return "the initial step fraction must be in (0, 1]";
  }
  if (this->globalRounds < 0 || this->iterationsPerRound < 1 || this->finalIterations < 0)
  {
    return "global ODT needs rounds >= 0, iterations per round >= 1 and final iterations >= 0";
  }
  if (!(this->perturbationScale > 0.0 && this->perturbationScale <= 1.0))
  {
    return "the perturbation scale must be in (0, 1]";
  }
  if (!(this->temperature >= 0.0) || !std::isfinite(this->temperature))
  {
    return "the temperature must be finite and non-negative";
  }
  if (!(this->coolingFactor > 0.0 && this->coolingFactor <= 1.0))
  {
    return "the cooling factor must be in (0, 1]";
  }
  SliverParameters sliver;
  sliver.angleBound = this->sliverAngleBound;
  sliver.maxRounds = this->sliverRounds;
  if (const std::string why = sliver.check(); !why.empty())
  {
    return why;
  }
  return {};
}

namespace
{

using Clock = std::chrono::steady_clock;

/// A signature of each vertex's star (its incident tetrahedra): the sum of a
/// hash of each incident tet's sorted vertex ids. Order independent, so no
/// sort of the whole mesh is needed; equal signatures mean (up to a 2^-64
/// collision) an unchanged 1-ring.
std::vector<std::uint64_t> OneRingSignatures(int numberOfPoints, const std::vector<Tetrahedron>& tets)
{
  std::vector<std::uint64_t> signature(numberOfPoints, 0);
  for (Tetrahedron t : tets)
  {
    std::sort(t.begin(), t.end());
    std::uint64_t h = 1469598103934665603ULL;
    for (int v : t)
    {
      h = (h ^ static_cast<std::uint64_t>(v + 1)) * 1099511628211ULL;
    }
    h ^= h >> 29; // mix the last multiplication's high bits down
    for (int v : t)
    {
      if (v < numberOfPoints)
      {
        signature[v] += h;
      }
    }
  }
  return signature;
}

int CountChangedSignatures(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b)
{
  int changed = 0;
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i)
  {
    changed += a[i] != b[i];
  }
  return changed + static_cast<int>(std::max(a.size(), b.size()) - n);
}

/// Measures the time spent in the wrapped triangulator.
class TimedTriangulator : public Triangulator
{
public:
  explicit TimedTriangulator(Triangulator& inner)
    : Inner(inner)
  {
  }
  TriangulationResult Triangulate(const std::vector<Vec3>& points) override
  {
    const auto start = Clock::now();
    TriangulationResult r = this->Inner.Triangulate(points);
    this->Seconds += std::chrono::duration<double>(Clock::now() - start).count();
    return r;
  }
  double Seconds = 0.0;

private:
  Triangulator& Inner;
};

double DomainVolume(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets)
{
  double v = 0.0;
  for (const Tetrahedron& t : tets)
  {
    v += SignedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
  }
  return v;
}

/// Samplings tried before an untriangulable start is an error, and the
/// sampler's relative clearance of each (the first is the sampler's default).
constexpr int MaximumSamplings = 4;
constexpr double ResamplingClearance[MaximumSamplings] = { 1e-3, 1e-2, 5e-2, 0.15 };

/// The state the optimisation stages share and the stages themselves.
class Driver
{
public:
  Driver(const SurfaceMesh& boundary, const DensityField& density, const MesherParameters& parameters,
    MesherResult& result, MesherVisitor* visitor, Triangulator& triangulator)
    : Boundary(boundary)
    , Density(density)
    , Parameters(parameters)
    , Result(result)
    , Visitor(visitor)
    , Tri(triangulator)
    , Guard(boundary)
    , Energy(boundary.points, triangulator, density)
  {
  }

  double Elapsed() const { return std::chrono::duration<double>(Clock::now() - this->Start).count(); }
  void Progress(double f, const char* stage)
  {
    if (this->Visitor)
    {
      this->Visitor->OnProgress(std::clamp(f, 0.0, 1.0), stage);
    }
  }
  bool Aborted() { return this->Visitor && this->Visitor->ShouldAbort(); }

  /// Stage 1: the boundary's CDT (kept for every sampling); false (with
  /// Result.error set, or stopReason Aborted) on failure.
  bool TetrahedraliseBoundary()
  {
    this->Progress(0.0, "boundary CDT");
    const TriangulationResult cdt = this->Tri.Triangulate(this->Boundary.points);
    if (cdt.status == TriangulationStatus::Stopped)
    {
      this->Result.stopReason = StopReason::Aborted;
      return false;
    }
    if (cdt.status != TriangulationStatus::Ok)
    {
      this->Result.error = "constrained Delaunay tetrahedralisation of the boundary failed: " + cdt.message;
      return false;
    }
    this->DomainPoints = this->Boundary.points;
    this->DomainPoints.insert(this->DomainPoints.end(), cdt.steinerPoints.begin(), cdt.steinerPoints.end());
    this->DomainTets = cdt.tets;
    this->CdtSteinerPoints = cdt.steinerPoints;
    this->EnclosedVolume = DomainVolume(this->DomainPoints, this->DomainTets);
    this->Guard.LimitMarginsByThickness(this->DomainPoints, this->DomainTets);
    if (!(this->EnclosedVolume > 0.0))
    {
      this->Result.error = "the boundary encloses no volume";
      return false;
    }
    return true;
  }

  /// Stage 2, sampling number `attempt` (0 first): the free points X; false
  /// (with Result.error set, or stopReason Aborted) on failure. A new
  /// sampling keeps farther from the boundary and leaves TetGen's Steiner
  /// points out (see Run).
  bool Sample(int attempt)
  {
    const int nb = static_cast<int>(this->Boundary.points.size());
    this->Progress(0.02, "sampling");
    SamplerParameters sampler;
    sampler.relativeClearance = ResamplingClearance[std::min(attempt, MaximumSamplings - 1)];
    // TetGen's own Steiner points closer to the boundary than a sample may be
    // would be refused as free points: left out (TetGen adds what it needs
    // again, and the optimiser absorbs it).
    std::vector<Vec3> freePoints;
    for (const Vec3& s : attempt == 0 ? this->CdtSteinerPoints : std::vector<Vec3>())
    {
      if (this->Guard.DistanceToBoundary(s, sampler.minimumClearance) >= sampler.minimumClearance)
      {
        freePoints.push_back(s);
      }
    }
    this->Result.steinerPoints = static_cast<int>(freePoints.size());
    const SampleResult samples = SampleInteriorPoints(this->DomainPoints, this->DomainTets, this->Density,
      this->Parameters.numberOfInteriorPoints, this->Rng, sampler, [&](double fraction) {
        this->Progress(0.02 + 0.03 * fraction, "sampling");
        return !this->Aborted();
      });
    if (samples.aborted)
    {
      this->Result.stopReason = StopReason::Aborted;
      return false;
    }
    if (!samples.error.empty())
    {
      this->Result.error = samples.error;
      return false;
    }
    freePoints.insert(freePoints.end(), samples.points.begin(), samples.points.end());
    this->X = ODTEnergy::Pack(freePoints);
    this->Spacing = std::cbrt(this->EnclosedVolume / static_cast<double>(nb + freePoints.size()));
    return true;
  }

  /// Appends one history row for the objective's current state.
  void Record(double energy, double gradientNorm, int round)
  {
    IterationRecord record;
    record.iteration = this->Iteration;
    record.round = round;
    record.energy = energy;
    record.gradientNorm = gradientNorm;
    const auto rings =
      OneRingSignatures(static_cast<int>(this->Energy.GetPoints().size()), this->Energy.GetTets());
    record.connectivityChanges = this->Rings.empty() ? 0 : CountChangedSignatures(this->Rings, rings);
    this->Rings = rings;
    record.seconds = this->Elapsed();
    this->Result.history.push_back(record);
    if (this->Visitor)
    {
      this->Visitor->OnIteration(record);
    }
    this->Progress(0.05 + 0.9 * this->Iteration / std::max(1, this->PlannedIterations), this->Stage);
  }

  /// Folds Steiner points of the last triangulation into the free points.
  bool AbsorbSteinerPoints()
  {
    const std::vector<Vec3>& steiner = this->Energy.GetLastTriangulation().steinerPoints;
    if (steiner.empty())
    {
      return false;
    }
    this->Result.steinerPoints += static_cast<int>(steiner.size());
    std::vector<Vec3> grown = ODTEnergy::Unpack(this->X);
    grown.insert(grown.end(), steiner.begin(), steiner.end());
    this->X = ODTEnergy::Pack(grown);
    return true;
  }

  /// L-BFGS for at most `iterations` iterations from X. The tolerance is
  /// relative to the first gradient norm of the whole run. Rows get `round`.
  LBFGSOutcome RunLBFGS(int iterations, int round, bool recordStart)
  {
    LBFGSParameters lbfgs;
    lbfgs.memory = this->Parameters.lbfgsMemory;
    lbfgs.gradientTolerance = this->Parameters.gradientTolerance;
    lbfgs.referenceGradientNorm = this->ReferenceGradient;
    lbfgs.initialStepLength = this->Parameters.initialStepFraction * this->Spacing;
    const Objective objective = [&](const Eigen::VectorXd& v, Eigen::VectorXd& g) { return this->Energy(v, g); };
    const Projection keepInside = [&](const Eigen::VectorXd& from, Eigen::VectorXd& to) {
      this->Guard.Project(from, to);
    };
    LBFGSOutcome total;
    Eigen::VectorXd beforeAbsorbing;
    for (int restart = 0;; ++restart)
    {
      lbfgs.maxIterations = iterations - total.iterations;
      const IterateObserver observer = [&](const LBFGSIterate& it) {
        if (it.iteration > 0 || (recordStart && restart == 0))
        {
          // A recorded start point after other rows (the final phase's
          // restored best state) is a step of its own.
          this->Iteration += it.iteration > 0 || !this->Result.history.empty();
          this->Record(it.energy, it.gradientNorm, round);
        }
        return !this->Aborted();
      };
      const int evaluationsBefore = this->Energy.GetNumberOfEvaluations();
      LBFGSOutcome outcome = MinimizeLBFGS(objective, this->X, lbfgs, observer, keepInside);
      if (outcome.reason == StopReason::Failed && restart > 0)
      {
        // The Steiner points absorbed for this restart made the
        // configuration one TetGen cannot triangulate: back to the state
        // before (where they are fixed points of the triangulation).
        this->X = beforeAbsorbing;
        Eigen::VectorXd gradient;
        this->Energy(this->X, gradient);
        this->Result.evaluations += this->Energy.GetNumberOfEvaluations() - evaluationsBefore;
        break;
      }
      this->Result.evaluations += this->Energy.GetNumberOfEvaluations() - evaluationsBefore;
      if (this->ReferenceGradient == 0.0)
      {
        this->ReferenceGradient = lbfgs.referenceGradientNorm = outcome.startGradientNorm;
        this->Result.initialGradientNorm = outcome.startGradientNorm;
        this->Result.initialEnergy = outcome.startEnergy;
      }
      this->Result.memoryResets += outcome.memoryResets;
      total.iterations += outcome.iterations;
      total.reason = outcome.reason;
      total.energy = outcome.energy;
      total.gradientNorm = outcome.gradientNorm;
      if (outcome.reason == StopReason::Failed || outcome.reason == StopReason::Aborted || restart >= 10)
      {
        break;
      }
      beforeAbsorbing = this->X;
      if (!this->AbsorbSteinerPoints())
      {
        break;
      }
    }
    return total;
  }

  /// AVV: all free vertices to the ρ-weighted mean of incident circumcentres.
  LBFGSOutcome RunAVV(int iterations)
  {
    LBFGSOutcome outcome;
    Eigen::VectorXd grad;
    const int evaluationsBefore = this->Energy.GetNumberOfEvaluations();
    double energy = this->Energy(this->X, grad);
    if (!std::isfinite(energy))
    {
      outcome.reason = StopReason::Failed;
      return outcome;
    }
    this->ReferenceGradient = this->Result.initialGradientNorm = grad.norm();
    this->Result.initialEnergy = energy;
    this->Record(energy, grad.norm(), 0);
    const double tolerance = this->Parameters.gradientTolerance * this->ReferenceGradient;
    const int nb = static_cast<int>(this->Boundary.points.size());
    outcome.reason = StopReason::IterationLimit;
    for (int k = 0; k < iterations; ++k)
    {
      if (grad.norm() <= tolerance)
      {
        outcome.reason = StopReason::Converged;
        break;
      }
      const std::vector<Vec3>& p = this->Energy.GetPoints();
      const std::vector<double>& rho = this->Energy.GetDensity();
      std::vector<Vec3> weighted(p.size(), Vec3::Zero());
      std::vector<double> mass(p.size(), 0.0);
      for (const Tetrahedron& t : this->Energy.GetTets())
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
      Eigen::VectorXd next = this->X;
      const Eigen::Index nf = this->X.size() / 3;
      for (Eigen::Index i = 0; i < nf; ++i)
      {
        const size_t v = nb + i;
        if (mass[v] > 0.0)
        {
          next.segment<3>(3 * i) = weighted[v] / mass[v];
        }
      }
      this->Guard.Project(this->X, next);
      Eigen::VectorXd nextGrad;
      const double nextEnergy = this->Energy(next, nextGrad);
      if (!std::isfinite(nextEnergy))
      {
        this->Energy(this->X, grad); // restore the state of X
        outcome.reason = StopReason::Stalled;
        break;
      }
      this->X.swap(next);
      grad.swap(nextGrad);
      energy = nextEnergy;
      ++outcome.iterations;
      ++this->Iteration;
      this->Record(energy, grad.norm(), 0);
      if (this->AbsorbSteinerPoints())
      {
        energy = this->Energy(this->X, grad);
      }
      if (this->Aborted())
      {
        outcome.reason = StopReason::Aborted;
        break;
      }
    }
    this->Result.evaluations += this->Energy.GetNumberOfEvaluations() - evaluationsBefore;
    outcome.energy = energy;
    outcome.gradientNorm = grad.norm();
    return outcome;
  }

  /// Each free vertex moves along a uniformly random direction by a uniform
  /// fraction of perturbationScale × the mean length of its edges (measured
  /// on the current triangulation), kept inside the domain.
  Eigen::VectorXd Perturbed()
  {
    const std::vector<Vec3>& p = this->Energy.GetPoints();
    const int nb = static_cast<int>(this->Boundary.points.size());
    std::vector<double> length(p.size(), 0.0);
    std::vector<int> count(p.size(), 0);
    for (const Tetrahedron& t : this->Energy.GetTets())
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
    Eigen::VectorXd moved = this->X;
    const Eigen::Index nf = this->X.size() / 3;
    for (Eigen::Index i = 0; i < nf; ++i)
    {
      const size_t v = nb + i;
      // Uniform direction on the sphere: z = cos θ uniform, φ uniform.
      const double z = this->Rng.Uniform(-1.0, 1.0), phi = this->Rng.Uniform(0.0, 2.0 * M_PI);
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const Vec3 direction(r * std::cos(phi), r * std::sin(phi), z);
      const double magnitude = this->Rng.Uniform() * this->Parameters.perturbationScale *
        (count[v] ? length[v] / count[v] : this->Spacing);
      moved.segment<3>(3 * i) += magnitude * direction;
    }
    this->Guard.Project(this->X, moved);
    return moved;
  }

  /// Paper Algorithm 2.
  LBFGSOutcome RunGlobal()
  {
    const MesherParameters& P = this->Parameters;
    this->Stage = "local ODT (L-BFGS)";
    LBFGSOutcome outcome = this->RunLBFGS(P.maxIterations, 0, true);
    if (outcome.reason == StopReason::Failed || outcome.reason == StopReason::Aborted)
    {
      return outcome;
    }
    double energy = outcome.energy;
    this->Result.localEnergy = energy;
    Eigen::VectorXd best = this->X;
    double bestEnergy = energy;
    Eigen::VectorXd current = this->X;
    const double referenceEnergy = energy;
    double temperature = P.temperature;
    for (int round = 1; round <= P.globalRounds; ++round)
    {
      this->Stage = "global ODT (annealing)";
      this->X = this->Perturbed();
      const size_t firstRow = this->Result.history.size();
      LBFGSOutcome trial = this->RunLBFGS(P.iterationsPerRound, round, false);
      if (trial.reason == StopReason::Failed)
      {
        this->X = current; // the perturbed state could not be triangulated
        continue;
      }
      if (trial.reason == StopReason::Aborted)
      {
        break;
      }
      // Acceptance is decided on the relative energy gap: scale free.
      const double gap = (energy - trial.energy) / referenceEnergy;
      const bool accept = trial.energy < energy ||
        (temperature > 0.0 && std::exp(gap / temperature) > this->Rng.Uniform());
      for (size_t r = firstRow; r < this->Result.history.size(); ++r)
      {
        this->Result.history[r].accepted = accept;
      }
      if (accept)
      {
        current = this->X;
        energy = trial.energy;
        ++this->Result.acceptedRounds;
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
        this->X = current;
      }
    }
    // Final L-BFGS from the best state; it cannot end above it (monotone).
    this->Stage = "global ODT (final L-BFGS)";
    this->X = best;
    Eigen::VectorXd grad;
    if (P.finalIterations > 0 && !this->Aborted())
    {
      outcome = this->RunLBFGS(P.finalIterations, P.globalRounds + 1, true);
    }
    else
    {
      outcome.energy = this->Energy(this->X, grad);
      outcome.gradientNorm = grad.norm();
      outcome.reason = this->Aborted() ? StopReason::Aborted : StopReason::IterationLimit;
    }
    if (outcome.reason == StopReason::Failed)
    {
      this->X = best;
      outcome.energy = this->Energy(this->X, grad);
      outcome.gradientNorm = grad.norm();
      outcome.reason = StopReason::IterationLimit;
    }
    return outcome;
  }

  /// Stage 3, from X.
  LBFGSOutcome Optimise()
  {
    const MesherParameters& P = this->Parameters;
    LBFGSOutcome outcome;
    switch (P.optimizer)
    {
      case Optimizer::LBFGS:
        this->PlannedIterations = P.maxIterations;
        this->Stage = "local ODT (L-BFGS)";
        outcome = this->RunLBFGS(P.maxIterations, 0, true);
        break;
      case Optimizer::AVV:
        this->PlannedIterations = P.maxIterations;
        this->Stage = "AVV";
        outcome = this->RunAVV(P.maxIterations);
        break;
      case Optimizer::GlobalODT:
        // Progress counts the local phase as if it used half its budget.
        this->PlannedIterations =
          P.maxIterations / 2 + P.globalRounds * P.iterationsPerRound + P.finalIterations;
        outcome = this->RunGlobal();
        break;
    }
    return outcome;
  }

  void Run()
  {
    if (!this->TetrahedraliseBoundary())
    {
      return;
    }
    const MesherParameters& P = this->Parameters;
    LBFGSOutcome outcome;
    // A sampled configuration TetGen cannot triangulate (its first
    // evaluation fails: the optimisers fail only there) is sampled again,
    // farther from the boundary.
    for (int attempt = 0;; ++attempt)
    {
      if (!this->Sample(attempt))
      {
        return;
      }
      outcome = this->Optimise();
      if (outcome.reason != StopReason::Failed)
      {
        break;
      }
      if (attempt + 1 >= MaximumSamplings)
      {
        this->Result.error = "no sampling of the interior points could be tetrahedralised with the boundary (" +
          std::to_string(MaximumSamplings) + " tried, each farther from the boundary); the last failure: " +
          this->Energy.GetLastTriangulation().message;
        return;
      }
      this->Result.resamplings = attempt + 1;
    }
    this->Result.stopReason = outcome.reason;
    this->Result.energy = outcome.energy;
    this->Result.finalGradientNorm = outcome.gradientNorm;
    this->Result.iterations = this->Iteration;
    // The objective's state is that of the last accepted iterate.
    this->Result.mesh.points = this->Energy.GetPoints();
    this->Result.mesh.tets = this->Energy.GetTets();
    this->Result.mesh.numberOfBoundaryPoints = static_cast<int>(this->Boundary.points.size());
    this->Result.density = this->Energy.GetDensity();
    this->Result.optimizerEnergy = outcome.energy;
    if (P.sliverPerturbation && outcome.reason != StopReason::Aborted)
    {
      this->Progress(0.95, "sliver perturbation");
      SliverParameters sliver;
      sliver.angleBound = P.sliverAngleBound;
      sliver.maxRounds = P.sliverRounds;
      sliver.randomSeed = P.randomSeed;
      const SliverOutcome s = PerturbSlivers(this->Result.mesh, this->Result.density, this->Density, this->Tri,
        this->Guard, sliver, [&]() { return !this->Aborted(); });
      this->Result.sliverRounds = s.rounds;
      this->Result.sliverMovesKept = s.movesKept;
      this->Result.slivers = s.slivers;
      this->Result.lockedSlivers = s.lockedSlivers;
      this->Result.sliverSeconds = s.seconds;
      this->Result.energy = MeshEnergy(this->Result.mesh.points, this->Result.mesh.tets, this->Result.density);
      if (s.reason == StopReason::Aborted)
      {
        this->Result.stopReason = StopReason::Aborted;
      }
    }
    this->Result.seconds = this->Elapsed();
    this->Progress(1.0, "done");
  }

private:
  const SurfaceMesh& Boundary;
  const DensityField& Density;
  const MesherParameters& Parameters;
  MesherResult& Result;
  MesherVisitor* Visitor;
  Triangulator& Tri;
  BoundaryGuard Guard;
  ODTEnergy Energy;
  /// The boundary's CDT: its points (boundary, then TetGen's Steiner points), tets, volume.
  std::vector<Vec3> DomainPoints, CdtSteinerPoints;
  std::vector<Tetrahedron> DomainTets;
  double EnclosedVolume = 0.0;
  Random Rng{ Parameters.randomSeed };
  Clock::time_point Start = Clock::now();
  Eigen::VectorXd X;
  double Spacing = 0.0;
  double ReferenceGradient = 0.0;
  int Iteration = 0;
  int PlannedIterations = 1;
  const char* Stage = "";
  std::vector<std::uint64_t> Rings;
};

void Run(const SurfaceMesh& boundary, const DensityField& density, const MesherParameters& parameters,
  MesherResult& result, MesherVisitor* visitor, Triangulator* userTriangulator)
{
  const std::string why = parameters.check();
  if (!why.empty())
  {
    result.error = why;
    return;
  }
  const int nb = static_cast<int>(boundary.points.size());
  if (nb < 4 || boundary.triangles.size() < 4)
  {
    result.error = "the boundary needs at least 4 points and 4 triangles";
    return;
  }
  std::unique_ptr<Triangulator> ownTriangulator;
  if (!userTriangulator)
  {
    auto tetgen = std::make_unique<TetGenTriangulator>(boundary.triangles, nb);
    tetgen->SetKeepGoing([visitor]() { return !(visitor && visitor->ShouldAbort()); });
    ownTriangulator = std::move(tetgen);
    userTriangulator = ownTriangulator.get();
  }
  TimedTriangulator triangulator(*userTriangulator);
  Driver driver(boundary, density, parameters, result, visitor, triangulator);
  driver.Run();
  result.triangulationSeconds = triangulator.Seconds;
}

} // namespace

void GenerateMesh(const SurfaceMesh& boundary, const DensityField& density, const MesherParameters& parameters,
  MesherResult& result, MesherVisitor* visitor, Triangulator* triangulator)
{
  result = MesherResult();
  try
  {
    Run(boundary, density, parameters, result, visitor, triangulator);
  }
  catch (const std::bad_alloc&)
  {
    result = MesherResult();
    result.error = "out of memory";
  }
  catch (const std::exception& e)
  {
    result = MesherResult();
    result.error = std::string("internal error: ") + e.what();
  }
  if (!result.error.empty())
  {
    result.mesh = TetMesh();
    result.density.clear();
  }
}

int CountConnectivityChanges(
  int numberOfPoints, const std::vector<Tetrahedron>& before, const std::vector<Tetrahedron>& after)
{
  return CountChangedSignatures(OneRingSignatures(numberOfPoints, before), OneRingSignatures(numberOfPoints, after));
}

} // namespace odt
