// SPDX-License-Identifier: BSD-3-Clause
#include "odtOptimizationState.h"

#include "odtIncrementalTriangulator.h"
#include "odtThreads.h"

#include <algorithm>

namespace odt
{

namespace
{

/// A signature of each vertex's star (its incident tetrahedra): the sum of a
/// hash of each incident tet's sorted vertex ids. Order independent, so no
/// sort of the whole mesh is needed; equal signatures mean (up to a 2^-64
/// collision) an unchanged 1-ring.
std::vector<std::uint64_t> OneRingSignatures(
  int numberOfPoints, const std::vector<Tetrahedron>& tets, ThreadPool* pool)
{
  // FNV-1a, 64 bit: offset basis and prime.
  constexpr std::uint64_t fnvOffset = 1469598103934665603ULL, fnvPrime = 1099511628211ULL;
  // The hashes on the threads, a wave of chunks at a time (a bounded
  // buffer: one slot per tet of the wave); the sums, which do not depend on
  // their order, on this thread.
  constexpr int HashGrain = 4096;
  constexpr int HashChunksPerWave = 16;
  const int n = static_cast<int>(tets.size());
  const int wave = HashGrain * HashChunksPerWave * (pool ? pool->GetNumberOfThreads() : 1);
  std::vector<std::uint64_t> hashes(static_cast<size_t>(std::min(n, wave)));
  std::vector<std::uint64_t> signature(numberOfPoints, 0);
  for (int first = 0; first < n; first += wave)
  {
    const int count = std::min(wave, n - first);
    ParallelFor(pool, count, HashGrain, [&](int begin, int end) {
      for (int i = begin; i < end; ++i)
      {
        Tetrahedron t = tets[first + i];
        // A sorting network of 5 exchanges (std::sort on 4 ints was 7% of a run).
        const auto order = [&](int a, int b) {
          if (t[a] > t[b])
            std::swap(t[a], t[b]);
        };
        order(0, 1);
        order(2, 3);
        order(0, 2);
        order(1, 3);
        order(1, 2);
        std::uint64_t h = fnvOffset;
        for (int v : t)
        {
          h = (h ^ static_cast<std::uint64_t>(v + 1)) * fnvPrime;
        }
        hashes[i] = h ^ (h >> 29); // mix the last multiplication's high bits down
      }
    });
    for (int i = 0; i < count; ++i)
    {
      for (int v : tets[first + i])
      {
        if (v < numberOfPoints)
        {
          signature[v] += hashes[i];
        }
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

/// Restarts of one L-BFGS run after Steiner points were absorbed: each one
/// adds the points TetGen needed to recover the boundary, which it stops
/// needing after very few; more means the configuration keeps degenerating.
constexpr int MaxSteinerRestarts = 10;

} // namespace

OptimizationState::OptimizationState(const SurfaceMesh& boundary, const DensityField& density,
  const MesherParameters& parameters, MesherResult& result, Visitor* visitor, Triangulator& triangulator)
  : Boundary(boundary)
  , Density(density)
  , Parameters(parameters)
  , Result(result)
  , Tri(triangulator)
  , Guard(boundary, BoundaryGuard::DefaultRelativeMargin, true)
  , Energy(boundary.points, triangulator, density)
  , Rng(parameters.randomSeed)
  , Visit(visitor)
{
}

double OptimizationState::Elapsed() const
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
}

bool OptimizationState::Aborted()
{
  return this->Visit && this->Visit->ShouldAbort();
}

void OptimizationState::BeginStage(const char* name, double start, double share, int plannedIterations)
{
  this->StageName = name;
  this->StageStart = start;
  this->StageShare = share;
  this->StagePlanned = std::max(1, plannedIterations);
  this->StageFirstIteration = this->Iteration;
  this->Progress(0.0);
}

void OptimizationState::Progress(double done)
{
  if (this->Visit)
  {
    const double fraction = std::clamp(done / this->StagePlanned, 0.0, 1.0);
    this->Reached = this->StageStart + this->StageShare * fraction;
    this->Visit->OnProgress(this->Reached, this->StageName);
  }
}

void OptimizationState::Record(double energy, double gradientNorm, int round)
{
  IterationRecord record;
  record.iteration = this->Iteration;
  record.round = round;
  record.energy = energy;
  record.gradientNorm = gradientNorm;
  const auto rings = OneRingSignatures(
    static_cast<int>(this->Energy.GetPoints().size()), this->Energy.GetTets(), this->Energy.GetThreadPool());
  record.connectivityChanges = this->Rings.empty() ? 0 : CountChangedSignatures(this->Rings, rings);
  this->Rings = rings;
  record.seconds = this->Elapsed();
  if (const IncrementalTriangulator* incremental = this->Tri.GetIncremental())
  {
    record.rebuilds = FullRebuilds(incremental->GetStatistics());
  }
  this->Result.history.push_back(record);
  if (this->Visit)
  {
    this->Visit->OnIteration(record);
  }
  this->Progress(this->Iteration - this->StageFirstIteration);
}

bool OptimizationState::AbsorbSteinerPoints()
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

LBFGSOutcome OptimizationState::RunLBFGS(int iterations, int round, bool recordStart)
{
  LBFGSParameters lbfgs;
  lbfgs.memory = this->Parameters.lbfgsMemory;
  lbfgs.gradientTolerance = this->Parameters.gradientTolerance;
  lbfgs.referenceGradientNorm = this->ReferenceGradient;
  lbfgs.initialStepLength = this->Parameters.initialStepFraction * this->Spacing;
  const Objective objective = [&](const Eigen::VectorXd& v, Eigen::VectorXd& g) { return this->Energy(v, g); };
  const Projection keepInside = [&](const Eigen::VectorXd& from, Eigen::VectorXd& to) {
    this->Guard.Project(from, to, this->Energy.GetThreadPool());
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
      // The Steiner points absorbed for this restart made the configuration
      // one TetGen cannot triangulate: back to the state before (where they
      // are fixed points of the triangulation), with its outcome.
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
    if (outcome.reason == StopReason::Failed || outcome.reason == StopReason::Aborted ||
      restart >= MaxSteinerRestarts)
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

void OptimizationState::FreezeMesh()
{
  this->Mesh.points = this->Energy.GetPoints();
  this->Mesh.tets = this->Energy.GetTets();
  this->Mesh.numberOfBoundaryPoints = this->NumberOfBoundaryPoints();
  this->PointDensity = this->Energy.GetDensity();
}

} // namespace odt
