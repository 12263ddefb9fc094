// SPDX-License-Identifier: BSD-3-Clause
#include "odtMesher.h"

#include "odtBoundaryGuard.h"
#include "odtEnergy.h"
#include "odtRandom.h"
#include "odtSampler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

namespace odt
{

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
  return {};
}

namespace
{

using Clock = std::chrono::steady_clock;

/// A hash of each vertex's sorted neighbour list: equal signatures mean
/// (up to a hash collision) an unchanged 1-ring.
std::vector<std::uint64_t> OneRingSignatures(int numberOfPoints, const std::vector<Tetrahedron>& tets)
{
  std::vector<std::pair<int, int>> edges;
  edges.reserve(12 * tets.size());
  for (const Tetrahedron& t : tets)
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        if (i != j)
        {
          edges.emplace_back(t[i], t[j]);
        }
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<std::uint64_t> signature(numberOfPoints, 1469598103934665603ULL);
  for (const auto& e : edges)
  {
    if (e.first < numberOfPoints)
    {
      std::uint64_t& h = signature[e.first];
      h = (h ^ static_cast<std::uint64_t>(e.second + 1)) * 1099511628211ULL;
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

void Run(const SurfaceMesh& boundary, const DensityField& density, const MesherParameters& parameters,
  MesherResult& result, MesherVisitor* visitor, Triangulator* userTriangulator)
{
  const auto start = Clock::now();
  const auto elapsed = [&]() { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const auto progress = [&](double f, const char* stage) {
    if (visitor)
    {
      visitor->OnProgress(std::clamp(f, 0.0, 1.0), stage);
    }
  };
  const auto aborted = [&]() { return visitor && visitor->ShouldAbort(); };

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
    ownTriangulator = std::make_unique<TetGenTriangulator>(boundary.triangles, nb);
    userTriangulator = ownTriangulator.get();
  }
  TimedTriangulator triangulator(*userTriangulator);

  // Stage 1: the boundary's constrained Delaunay tetrahedralisation.
  progress(0.0, "boundary CDT");
  TriangulationResult cdt = triangulator.Triangulate(boundary.points);
  if (cdt.status != TriangulationStatus::Ok)
  {
    result.error = "constrained Delaunay tetrahedralisation of the boundary failed: " + cdt.message;
    return;
  }
  std::vector<Vec3> boundaryAndSteiner = boundary.points;
  boundaryAndSteiner.insert(boundaryAndSteiner.end(), cdt.steinerPoints.begin(), cdt.steinerPoints.end());
  result.steinerPoints = static_cast<int>(cdt.steinerPoints.size());
  const double volume = DomainVolume(boundaryAndSteiner, cdt.tets);
  if (!(volume > 0.0))
  {
    result.error = "the boundary encloses no volume";
    return;
  }

  // Stage 2: interior points with probability ∝ ρ.
  progress(0.02, "sampling");
  Random random(parameters.randomSeed);
  std::vector<Vec3> freePoints(cdt.steinerPoints);
  {
    std::vector<Vec3> samples = SampleInteriorPoints(
      boundaryAndSteiner, cdt.tets, density, parameters.numberOfInteriorPoints, random, [&]() { return !aborted(); });
    freePoints.insert(freePoints.end(), samples.begin(), samples.end());
  }
  if (aborted())
  {
    result.stopReason = StopReason::Aborted;
    result.error = "aborted while sampling the interior points";
    return;
  }

  // Stage 3: local ODT by L-BFGS. Restarted (with a fresh memory) only when
  // TetGen added Steiner points, which then become free variables.
  std::vector<std::uint64_t> previousRings;
  int iterationOffset = 0;
  ODTEnergy* current = nullptr;
  const double spacing = std::cbrt(volume / static_cast<double>(nb + freePoints.size()));
  LBFGSParameters lbfgs;
  lbfgs.memory = parameters.lbfgsMemory;
  lbfgs.gradientTolerance = parameters.gradientTolerance;
  lbfgs.initialStepLength = parameters.initialStepFraction * spacing;
  int budget = parameters.maxIterations;
  Eigen::VectorXd x = ODTEnergy::Pack(freePoints);
  std::unique_ptr<ODTEnergy> energy;
  const BoundaryGuard guard(boundary);
  for (int restart = 0;; ++restart)
  {
    energy = std::make_unique<ODTEnergy>(boundary.points, triangulator, density);
    current = energy.get();
    lbfgs.maxIterations = budget;
    const auto observer = [&](const LBFGSIterate& it) {
      if (it.iteration == 0 && restart > 0)
      {
        return !aborted(); // restart after Steiner points: not a new row
      }
      IterationRecord record;
      record.iteration = iterationOffset + it.iteration;
      record.energy = it.energy;
      record.gradientNorm = it.gradientNorm;
      const auto rings = OneRingSignatures(static_cast<int>(current->GetPoints().size()), current->GetTets());
      record.connectivityChanges = previousRings.empty() ? 0 : CountChangedSignatures(previousRings, rings);
      previousRings = rings;
      record.seconds = elapsed();
      result.history.push_back(record);
      if (visitor)
      {
        visitor->OnIteration(record);
      }
      progress(0.05 + 0.9 * record.iteration / std::max(1, parameters.maxIterations), "local ODT (L-BFGS)");
      return !aborted();
    };
    const Objective objective = [&](const Eigen::VectorXd& v, Eigen::VectorXd& g) { return (*current)(v, g); };
    const Projection keepInside = [&](const Eigen::VectorXd& from, Eigen::VectorXd& to) { guard.Project(from, to); };
    LBFGSOutcome outcome = MinimizeLBFGS(objective, x, lbfgs, observer, keepInside);
    if (restart == 0)
    {
      // The tolerance stays relative to the first start point's gradient.
      result.initialGradientNorm = lbfgs.referenceGradientNorm = outcome.startGradientNorm;
      result.initialEnergy = outcome.startEnergy;
    }
    result.memoryResets += outcome.memoryResets;
    result.stopReason = outcome.reason;
    result.energy = outcome.energy;
    result.finalGradientNorm = outcome.gradientNorm;
    iterationOffset += outcome.iterations;
    budget -= outcome.iterations;
    result.evaluations += current->GetNumberOfEvaluations();
    if (outcome.reason == StopReason::Failed)
    {
      result.error = "the initial configuration could not be triangulated: " + current->GetLastTriangulation().message;
      return;
    }
    const std::vector<Vec3>& steiner = current->GetLastTriangulation().steinerPoints;
    if (steiner.empty() || restart >= 10 || outcome.reason == StopReason::Aborted)
    {
      break;
    }
    result.steinerPoints += static_cast<int>(steiner.size());
    std::vector<Vec3> grown = ODTEnergy::Unpack(x);
    grown.insert(grown.end(), steiner.begin(), steiner.end());
    x = ODTEnergy::Pack(grown);
  }
  result.iterations = iterationOffset;
  // The objective's state is that of the last accepted iterate.
  result.mesh.points = current->GetPoints();
  result.mesh.tets = current->GetTets();
  result.mesh.numberOfBoundaryPoints = nb;
  result.density = current->GetDensity();
  result.triangulationSeconds = triangulator.Seconds;
  result.seconds = elapsed();
  progress(1.0, "done");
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
