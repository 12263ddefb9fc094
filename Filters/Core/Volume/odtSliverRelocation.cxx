// SPDX-License-Identifier: BSD-3-Clause
// Sliver perturbation on the persistent mesh (odtSliverPerturbation.h,
// PerturbSliversLocally): every candidate move of a sliver's free vertex is
// tried on the true constrained Delaunay triangulation, repaired around the
// vertex only (IncrementalTriangulator::MoveVertex), instead of batching the
// moves of a round into two whole re-triangulations.
#include "odtSliverPerturbation.h"

#include "odtGeometry.h"
#include "odtIncrementalTriangulator.h"
#include "odtQuality.h"
#include "odtRandom.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace odt
{

namespace
{

/// Candidate steps along each direction, as fractions of the vertex's mean
/// edge length: the range of Tournois, Srinivasan and Alliez (2009).
constexpr double StepFractions[] = { 0.05, 0.1, 0.2, 0.3 };
/// Random directions tried per vertex, besides the two gradients (new ones
/// every round).
constexpr int RandomDirections = 6;
/// Candidates (of the 32) tried first on the true triangulation: the best
/// scored with the vertex's connectivity kept (the rest only if none helps).
constexpr size_t TrueTrials = 4;
/// Rounds in a row without fewer slivers before the stage gives up: what is
/// left is out of reach of the rules (e.g. wedges between a coarse boundary
/// and a fine interior).
constexpr int RoundsWithoutProgress = 3;
/// Failed attempts (rounds in which its vertex tried found no improving
/// move) after which a sliver is given up: one per vertex.
constexpr int AttemptsPerSliver = 4;
/// Trial moves per free vertex of the mesh the stage may spend in all: a
/// bound on its work (reached only where slivers are out of reach, e.g. a
/// boundary much coarser than the interior; the cube needs 0.03 per vertex).
constexpr int TrialsPerFreeVertex = 8;
/// Local TetGen re-triangulations (the relocation's last local fallback,
/// each a TetGen call in a child process) the stage may cause, at least
/// MinimumRegionBudget: a bound on its work where trial moves keep
/// inverting tets no flip can repair (a kept UV sphere's pole fans made
/// 70,000 of them, minutes). The cube needs 0 to 2.
constexpr int FreeVerticesPerRegion = 16;
constexpr long MinimumRegionBudget = 64;

class LocalSlivers
{
public:
  LocalSlivers(IncrementalTriangulator& tri, const BoundaryGuard& guard, const SliverParameters& parameters)
    : Tri(tri)
    , Mesh(tri.GetMesh())
    , Guard(guard)
    , Bound(parameters.angleBound)
    , Rng(parameters.randomSeed ^ 0x5bd1e995ULL)
  {
  }

  int NumberOfBoundaryPoints = 0;
  int NumberOfFree = 0; ///< vertices [NumberOfBoundaryPoints, NumberOfFree) may move

  double Quality(int t)
  {
    if (static_cast<size_t>(t) >= this->MinAngle.size())
    {
      this->MinAngle.resize(this->Mesh.GetTetCapacity(), -1.0);
      this->Generation.resize(this->Mesh.GetTetCapacity(), 0);
    }
    if (this->MinAngle[t] < 0.0 || this->Generation[t] != this->Mesh.GetGeneration(t))
    {
      const Tetrahedron& T = this->Mesh.GetTet(t);
      const std::vector<Vec3>& x = this->Mesh.GetPoints();
      this->MinAngle[t] = ComputeTetQuality(x[T[0]], x[T[1]], x[T[2]], x[T[3]]).minDihedral;
      this->Generation[t] = this->Mesh.GetGeneration(t);
    }
    return this->MinAngle[t];
  }
  /// The vertex moved: its star's cached qualities are stale.
  void Invalidate(int v)
  {
    this->Mesh.GetStar(v, this->Star);
    for (int t : this->Star)
    {
      if (static_cast<size_t>(t) < this->MinAngle.size())
      {
        this->MinAngle[t] = -1.0;
      }
    }
  }
  bool Free(int v) const { return v >= this->NumberOfBoundaryPoints && v < this->NumberOfFree; }
  bool IsSliver(int t)
  {
    const Tetrahedron& T = this->Mesh.GetTet(t);
    return this->Quality(t) < this->Bound && (this->Free(T[0]) || this->Free(T[1]) || this->Free(T[2]) || this->Free(T[3]));
  }

  /// Smallest dihedral angle of v's star and of the tets the last move made.
  double Around(int v, bool withChanged)
  {
    double worst = 180.0;
    this->Mesh.GetStar(v, this->Star);
    for (int t : this->Star)
    {
      worst = std::min(worst, this->Quality(t));
    }
    if (withChanged)
    {
      for (int t : this->Tri.GetChangedTets())
      {
        if (this->Mesh.IsAlive(t))
        {
          worst = std::min(worst, this->Quality(t));
        }
      }
    }
    return worst;
  }

  bool Move(int v, const Vec3& p)
  {
    this->Invalidate(v);
    const bool moved = this->Tri.MoveVertex(v, p);
    this->Invalidate(v);
    return moved;
  }

  /// Tries the perturbation rules on v, keeps the best move that raises the
  /// smallest dihedral angle around it; true when one was kept.
  bool Improve(int v, int sliver, int& tried)
  {
    const std::vector<Vec3>& x = this->Mesh.GetPoints();
    const Vec3 from = x[v];
    const double before = this->Around(v, false);
    double meanEdge = 0.0;
    int edges = 0;
    for (int t : this->Star)
    {
      for (int w : this->Mesh.GetTet(t))
      {
        if (w != v)
        {
          meanEdge += (x[w] - from).norm();
          ++edges;
        }
      }
    }
    meanEdge /= std::max(1, edges);
    // The rules of Tournois et al.: grow the sliver's circumsphere (flip it
    // away), grow its volume (away from the opposite face), random.
    const Tetrahedron S = this->Mesh.GetTet(sliver);
    const int slot = this->Mesh.LocalIndex(sliver, v);
    std::vector<Vec3> directions;
    {
      const Vec3 corners[4] = { x[S[0]], x[S[1]], x[S[2]], x[S[3]] };
      directions.push_back(CircumradiusGrowth(corners, slot, meanEdge));
      const Triangle f = this->Mesh.GetFace(sliver, slot); // (f, v) positive: its normal points to v
      directions.push_back((x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]));
      for (int k = 0; k < RandomDirections; ++k)
      {
        directions.push_back(RandomUnitVector(this->Rng));
      }
    }
    // Every candidate is first scored on v's link with its connectivity
    // kept (cheap); the best few are then tried on the true triangulation.
    std::vector<Triangle> link;
    for (int t : this->Star)
    {
      link.push_back(this->Mesh.GetFace(t, this->Mesh.LocalIndex(t, v))); // (face, v) positive
    }
    const auto predicted = [&](const Vec3& p) {
      double worst = 180.0;
      for (const Triangle& f : link)
      {
        if (!(SignedVolume(x[f[0]], x[f[1]], x[f[2]], p) > 0.0))
        {
          return -1.0;
        }
        worst = std::min(worst, ComputeTetQuality(x[f[0]], x[f[1]], x[f[2]], p).minDihedral);
      }
      return worst;
    };
    std::vector<std::pair<double, Vec3>> candidates;
    for (const Vec3& d : directions)
    {
      if (!(d.norm() > 0.0) || !d.allFinite())
      {
        continue;
      }
      for (double fraction : StepFractions)
      {
        Eigen::VectorXd a(3), b(3);
        a = from;
        b = from + fraction * meanEdge * d.normalized();
        this->Guard.Project(a, b);
        const Vec3 p = b;
        if (p != from)
        {
          candidates.emplace_back(predicted(p), p);
        }
      }
    }
    // Best predicted first; ties keep the rules' order (stable).
    std::stable_sort(candidates.begin(), candidates.end(),
      [](const std::pair<double, Vec3>& a, const std::pair<double, Vec3>& b) { return a.first > b.first; });
    double best = before;
    Vec3 bestPosition = from;
    // The best predicted few first; all the others only when none of those
    // helped (the prediction misses what flips do: hard slivers need them).
    for (size_t i = 0; i < candidates.size() && (i < TrueTrials || bestPosition == from); ++i)
    {
      const Vec3& p = candidates[i].second;
      ++tried;
      if (!this->Move(v, p))
      {
        continue;
      }
      const double after = this->Around(v, true);
      if (after > best)
      {
        best = after;
        bestPosition = p;
      }
      this->Move(v, from);
    }
    if (bestPosition == from)
    {
      return false;
    }
    return this->Move(v, bestPosition);
  }

private:
  IncrementalTriangulator& Tri;
  const Tetrahedralization& Mesh;
  const BoundaryGuard& Guard;
  double Bound;
  Random Rng;
  std::vector<double> MinAngle;
  std::vector<std::uint32_t> Generation;
  std::vector<int> Star;
};

} // namespace

SliverOutcome PerturbSliversLocally(TetMesh& mesh, std::vector<double>& density, const DensityField& rho,
  IncrementalTriangulator& triangulator, const BoundaryGuard& guard, const SliverParameters& parameters,
  Visitor* visitor)
{
  const auto start = std::chrono::steady_clock::now();
  SliverOutcome outcome;
  const int nb = mesh.numberOfBoundaryPoints;
  // The triangulator's mesh is that of the points given (a no-op when they
  // are its last call's).
  const TriangulationResult synced = triangulator.Triangulate(mesh.points);
  if (synced.status != TriangulationStatus::Ok)
  {
    outcome.reason = StopReason::Failed;
    return outcome;
  }
  const Tetrahedralization& M = triangulator.GetMesh();
  LocalSlivers slivers(triangulator, guard, parameters);
  slivers.NumberOfBoundaryPoints = nb;
  slivers.NumberOfFree = static_cast<int>(mesh.points.size() - synced.steinerPoints.size());
  const auto collect = [&]() {
    std::vector<std::pair<double, int>> list;
    for (int t = 0; t < M.GetTetCapacity(); ++t)
    {
      if (M.IsAlive(t) && slivers.IsSliver(t))
      {
        list.emplace_back(slivers.Quality(t), t);
      }
    }
    std::sort(list.begin(), list.end());
    return list;
  };
  std::vector<std::pair<double, int>> list = collect();
  size_t fewest = list.size();
  std::map<Tetrahedron, int> failures; ///< failed attempts per sliver (its sorted vertices)
  int idle = 0; // rounds in a row that did not lower the number of slivers
  const long budget = static_cast<long>(TrialsPerFreeVertex) * std::max(1, slivers.NumberOfFree - nb);
  const RelocationStatistics& statistics = triangulator.GetStatistics();
  const auto regionCalls = [&statistics]() { return statistics.regionRepairs + statistics.regionFailures; };
  const long regionsBefore = regionCalls();
  const long regionBudget =
    std::max(MinimumRegionBudget, static_cast<long>((slivers.NumberOfFree - nb) / FreeVerticesPerRegion));
  const auto withinBudget = [&]() {
    return outcome.movesTried < budget && regionCalls() - regionsBefore < regionBudget;
  };
  for (int round = 0; round < parameters.maxRounds && !list.empty() && withinBudget(); ++round)
  {
    if (visitor)
    {
      visitor->OnProgress(static_cast<double>(round) / parameters.maxRounds, "sliver perturbation");
    }
    if (visitor && visitor->ShouldAbort())
    {
      outcome.reason = StopReason::Aborted;
      break;
    }
    ++outcome.rounds;
    for (const auto& [quality, t] : list)
    {
      (void)quality;
      if (!M.IsAlive(t) || !slivers.IsSliver(t) || !withinBudget())
      {
        continue; // fixed (or replaced) by an earlier move of this round
      }
      // One free vertex per sliver and round, rotating with the round; a
      // sliver whose vertices all failed is given up (until a move elsewhere
      // makes a new one of it).
      const Tetrahedron T = M.GetTet(t);
      Tetrahedron key = T;
      std::sort(key.begin(), key.end());
      int& failed = failures[key];
      if (failed >= AttemptsPerSliver)
      {
        continue;
      }
      for (int k = 0; k < 4; ++k)
      {
        const int v = T[(k + round) % 4];
        if (slivers.Free(v))
        {
          const bool improved = slivers.Improve(v, t, outcome.movesTried);
          outcome.movesKept += improved;
          failed += !improved;
          break;
        }
      }
    }
    list = collect();
    idle = list.size() < fewest ? 0 : idle + 1;
    fewest = std::min(fewest, list.size());
    if (idle >= RoundsWithoutProgress)
    {
      break;
    }
  }
  // The result: the triangulator's mesh, its points in the mesh's order.
  const std::vector<Vec3>& x = M.GetPoints();
  std::copy(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mesh.points.size()), mesh.points.begin());
  M.GetTets(mesh.tets);
  for (int v = nb; v < static_cast<int>(mesh.points.size()); ++v)
  {
    density[v] = rho.Evaluate(mesh.points[v]);
  }
  outcome.slivers = static_cast<int>(list.size());
  outcome.lockedSlivers = 0;
  for (int t = 0; t < M.GetTetCapacity(); ++t)
  {
    if (!M.IsAlive(t) || slivers.Quality(t) >= parameters.angleBound)
    {
      continue;
    }
    const Tetrahedron& T = M.GetTet(t);
    outcome.lockedSlivers += std::all_of(T.begin(), T.end(), [&](int v) { return v < nb; });
  }
  if (outcome.reason != StopReason::Aborted)
  {
    outcome.reason = outcome.slivers == 0 ? StopReason::Converged : StopReason::IterationLimit;
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

} // namespace odt
