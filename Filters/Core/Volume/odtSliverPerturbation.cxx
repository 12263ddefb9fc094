// SPDX-License-Identifier: BSD-3-Clause
#include "odtSliverPerturbation.h"

#include "odtEnergy.h"
#include "odtGeometry.h"
#include "odtIncrementalTriangulator.h"
#include "odtQuality.h"
#include "odtRandom.h"
#include "odtStages.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace odt
{

Vec3 CircumradiusGrowth(const Vec3 corners[4], int slot, double meanEdge)
{
  const auto squaredCircumradius = [](const Vec3* c) {
    const double volume = SignedVolume(c[0], c[1], c[2], c[3]);
    const Vec3 w = WeightedCircumcentreOffset(c[0], c[1], c[2], c[3]);
    return volume != 0.0 ? w.squaredNorm() / (volume * volume) : 0.0;
  };
  // By central differences (R² is smooth away from flat tets).
  const double h = 1e-7 * std::max(1e-300, meanEdge);
  Vec3 g = Vec3::Zero();
  for (int k = 0; k < 3; ++k)
  {
    Vec3 plus[4] = { corners[0], corners[1], corners[2], corners[3] };
    Vec3 minus[4] = { corners[0], corners[1], corners[2], corners[3] };
    plus[slot][k] += h;
    minus[slot][k] -= h;
    g[k] = squaredCircumradius(plus) - squaredCircumradius(minus);
  }
  return g;
}

std::string SliverParameters::check() const
{
  if (!(this->angleBound > 0.0 && this->angleBound <= 60.0))
  {
    return "the sliver angle bound must be in (0, 60] degrees";
  }
  if (this->maxRounds < 0)
  {
    return "the sliver round budget must be non-negative";
  }
  return {};
}

namespace
{

struct DihedralQuality
{
  std::vector<double> tetMin;  ///< smallest dihedral angle per tet
  std::vector<double> starMin; ///< smallest dihedral angle around each vertex
};

DihedralQuality Measure(const TetMesh& mesh)
{
  DihedralQuality q;
  q.tetMin.resize(mesh.tets.size());
  q.starMin.assign(mesh.points.size(), 180.0);
  for (size_t t = 0; t < mesh.tets.size(); ++t)
  {
    const Tetrahedron& T = mesh.tets[t];
    q.tetMin[t] =
      ComputeTetQuality(mesh.points[T[0]], mesh.points[T[1]], mesh.points[T[2]], mesh.points[T[3]]).minDihedral;
    for (int v : T)
    {
      q.starMin[v] = std::min(q.starMin[v], q.tetMin[t]);
    }
  }
  return q;
}

/// The slivers (smallest dihedral angle below `bound`) of `mesh` with a free
/// vertex; `locked` (if given) receives those whose four vertices are
/// boundary points (the first `nb`).
int CountSlivers(const TetMesh& mesh, const DihedralQuality& quality, int nb, double bound, int* locked)
{
  int fixable = 0, fixed = 0;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
  {
    if (quality.tetMin[t] < bound)
    {
      const bool allBoundary = std::all_of(mesh.tets[t].begin(), mesh.tets[t].end(), [&](int v) { return v < nb; });
      (allBoundary ? fixed : fixable) += 1;
    }
  }
  if (locked)
  {
    *locked = fixed;
  }
  return fixable;
}

/// Per vertex: the sum and number of its edges' lengths, and its tets.
struct VertexStars
{
  std::vector<double> edgeSum;
  std::vector<int> edgeCount;
  std::vector<std::vector<int>> tets;

  explicit VertexStars(const TetMesh& mesh)
    : edgeSum(mesh.points.size(), 0.0)
    , edgeCount(mesh.points.size(), 0)
    , tets(mesh.points.size())
  {
    for (size_t t = 0; t < mesh.tets.size(); ++t)
    {
      const Tetrahedron& T = mesh.tets[t];
      for (int i = 0; i < 4; ++i)
      {
        this->tets[T[i]].push_back(static_cast<int>(t));
        for (int j = i + 1; j < 4; ++j)
        {
          const double l = (mesh.points[T[i]] - mesh.points[T[j]]).norm();
          this->edgeSum[T[i]] += l;
          this->edgeSum[T[j]] += l;
          ++this->edgeCount[T[i]];
          ++this->edgeCount[T[j]];
        }
      }
    }
  }

  double MeanEdge(int v) const { return this->edgeSum[v] / std::max(1, this->edgeCount[v]); }
};

/// The perturbation rules' directions for the vertex in `slot` of the tet
/// with `corners`: ∇ R² (grow the circumsphere), ∇ volume, six random ones.
std::vector<Vec3> PerturbationDirections(const Vec3 corners[4], int slot, double meanEdge, Random& random)
{
  std::vector<Vec3> directions;
  directions.push_back(CircumradiusGrowth(corners, slot, meanEdge)); // ∇ R²
  // ∇ volume: the normal of the opposite face, towards the vertex.
  const Vec3& a = corners[(slot + 1) % 4];
  const Vec3& b = corners[(slot + 2) % 4];
  const Vec3& c = corners[(slot + 3) % 4];
  Vec3 n = (b - a).cross(c - a);
  directions.push_back(n.dot(corners[slot] - a) < 0.0 ? -n : n);
  for (int k = 0; k < 6; ++k)
  {
    directions.push_back(RandomUnitVector(random));
  }
  return directions;
}

/// The faces opposite v in the tets `star`, oriented so that (v, face) has
/// the orientation of the tet.
std::vector<std::array<int, 3>> StarLink(const TetMesh& mesh, const std::vector<int>& star, int v)
{
  std::vector<std::array<int, 3>> link;
  for (int s : star)
  {
    const Tetrahedron& S = mesh.tets[s];
    int at = 0;
    while (S[at] != v)
    {
      ++at;
    }
    // Replacing S[at] by the new position keeps S's vertex order.
    link.push_back({ S[(at + 1) % 4], S[(at + 2) % 4], S[(at + 3) % 4] });
    if (at % 2 == 1)
    {
      std::swap(link.back()[1], link.back()[2]); // odd slot: keep orientation
    }
  }
  return link;
}

/// The smallest dihedral angle of the tets the link would form with a vertex
/// at q; -1 if one of them is inverted or flat.
double StarScore(const TetMesh& mesh, const std::vector<std::array<int, 3>>& link, const Vec3& q)
{
  double worst = 180.0;
  for (const auto& f : link)
  {
    const Vec3 &a = mesh.points[f[0]], &b = mesh.points[f[1]], &c = mesh.points[f[2]];
    if (!(SignedVolume(q, a, b, c) > 0.0))
    {
      return -1.0;
    }
    worst = std::min(worst, ComputeTetQuality(q, a, b, c).minDihedral);
  }
  return worst;
}

/// from + step·d/|d|, shortened by the guard where it would cross the boundary.
Vec3 GuardedStep(const BoundaryGuard& guard, const Vec3& from, const Vec3& d, double step)
{
  Eigen::VectorXd a(3), b(3);
  a = from;
  b = from + step * d.normalized();
  guard.Project(a, b);
  return b;
}

/**
 * Where to move the free vertex `chosen` of sliver `t`: candidate moves
 * along the perturbation rules, scored on the vertex's current link (the
 * tets the moved vertex would form with the faces opposite it in its star,
 * if the connectivity did not change). The best candidate that improves the
 * star's smallest angle is kept; the true constrained Delaunay
 * triangulation then confirms it. When none does, a move of the rotating
 * rules. The vertex's position when there is no move.
 */
Vec3 PerturbationMove(const TetMesh& mesh, const VertexStars& stars, const DihedralQuality& quality, int t, int chosen,
  const BoundaryGuard& guard, int round, Random& random)
{
  const Tetrahedron& T = mesh.tets[t];
  int slot = 0;
  while (T[slot] != chosen)
  {
    ++slot;
  }
  Vec3 corners[4];
  for (int k = 0; k < 4; ++k)
  {
    corners[k] = mesh.points[T[k]];
  }
  const double meanEdge = stars.MeanEdge(chosen);
  const std::vector<Vec3> directions = PerturbationDirections(corners, slot, meanEdge, random);
  const std::vector<std::array<int, 3>> link = StarLink(mesh, stars.tets[chosen], chosen);
  const Vec3 from = mesh.points[chosen];
  double bestScore = quality.starMin[chosen];
  Vec3 best = from;
  static const double steps[] = { 0.05, 0.1, 0.2, 0.3 };
  for (const Vec3& d : directions)
  {
    if (!(d.norm() > 0.0) || !d.allFinite())
    {
      continue;
    }
    for (double fraction : steps)
    {
      const Vec3 b = GuardedStep(guard, from, d, fraction * meanEdge);
      const double score = StarScore(mesh, link, b);
      if (score > bestScore)
      {
        bestScore = score;
        best = b;
      }
    }
  }
  if (best == from)
  {
    // No move improves the star with its connectivity kept: the sliver
    // has to be flipped away. Take a move of the rotating rules (grow
    // the circumsphere, grow the volume, random) and step sizes, and let
    // the re-triangulation decide.
    const Vec3& d = directions[round % 2 == 0 ? 0 : 1 + (round / 2) % 7];
    if (d.norm() > 0.0 && d.allFinite())
    {
      best = GuardedStep(guard, from, d, steps[(round / 2) % 4] * meanEdge);
    }
  }
  return best;
}

/// The vertices one round moved and where they were.
struct RoundMoves
{
  std::vector<int> moved;
  std::vector<Vec3> previous;
};

/// One round's moves, applied to mesh.points: for the slivers, worst first,
/// a free vertex not next to one moved already (the first tried rotates
/// with the round) and its PerturbationMove.
RoundMoves MoveSliverVertices(TetMesh& mesh, const DihedralQuality& quality, const BoundaryGuard& guard,
  double bound, int round, Random& random)
{
  const int nb = mesh.numberOfBoundaryPoints;
  const VertexStars stars(mesh);
  std::vector<int> order;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
  {
    if (quality.tetMin[t] < bound)
    {
      order.push_back(static_cast<int>(t));
    }
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return quality.tetMin[a] < quality.tetMin[b]; });

  // Choose independent vertices and their moves.
  std::vector<char> blocked(mesh.points.size(), 0);
  RoundMoves moves;
  for (int t : order)
  {
    const Tetrahedron& T = mesh.tets[t];
    int chosen = -1;
    for (int k = 0; k < 4 && chosen < 0; ++k)
    {
      const int v = T[(k + round) % 4]; // rotate which vertex is tried first
      if (v >= nb && !blocked[v])
      {
        chosen = v;
      }
    }
    if (chosen < 0)
    {
      continue;
    }
    const Vec3 from = mesh.points[chosen];
    const Vec3 best = PerturbationMove(mesh, stars, quality, t, chosen, guard, round, random);
    if (best == from)
    {
      continue;
    }
    moves.moved.push_back(chosen);
    moves.previous.push_back(from);
    mesh.points[chosen] = best;
    // Block the vertex and its neighbours for this round.
    for (int s : stars.tets[chosen])
    {
      for (int v : mesh.tets[s])
      {
        blocked[v] = 1;
      }
    }
  }
  return moves;
}

/**
 * Re-triangulates `mesh` after a round's moves, keeps the moves that
 * improved their vertex's star and undoes the others; the whole round is
 * undone (mesh and quality as before it) when the triangulation fails or
 * the slivers grow in number. Updates the outcome's sliver counts and kept
 * moves.
 */
void SettleRound(TetMesh& mesh, DihedralQuality& quality, Triangulator& triangulator, const RoundMoves& moves,
  double bound, SliverOutcome& outcome)
{
  const std::vector<int>& moved = moves.moved;
  const std::vector<Vec3>& previous = moves.previous;
  const TetMesh before = [&]() {
    TetMesh m = mesh;
    for (size_t i = 0; i < moved.size(); ++i)
    {
      m.points[moved[i]] = previous[i];
    }
    return m;
  }();
  const DihedralQuality beforeQuality = quality;
  const auto triangulate = [&]() {
    TriangulationResult r = triangulator.Triangulate(mesh.points);
    if (r.status != TriangulationStatus::Ok || !r.steinerPoints.empty())
    {
      return false;
    }
    mesh.tets = std::move(r.tets);
    return true;
  };
  bool ok = triangulate();
  if (ok)
  {
    // Keep the moves that improved their vertex's star; undo the others.
    const DihedralQuality after = Measure(mesh);
    bool undone = false;
    for (size_t i = 0; i < moved.size(); ++i)
    {
      if (!(after.starMin[moved[i]] > beforeQuality.starMin[moved[i]]))
      {
        mesh.points[moved[i]] = previous[i];
        undone = true;
      }
    }
    ok = !undone || triangulate();
  }
  if (ok)
  {
    quality = Measure(mesh);
    int locked = 0;
    const int slivers = CountSlivers(mesh, quality, mesh.numberOfBoundaryPoints, bound, &locked);
    if (slivers > outcome.slivers)
    {
      ok = false;
    }
    else
    {
      outcome.slivers = slivers;
      outcome.lockedSlivers = locked;
      for (size_t i = 0; i < moved.size(); ++i)
      {
        outcome.movesKept += mesh.points[moved[i]] != previous[i];
      }
    }
  }
  if (!ok)
  {
    mesh = before;
    quality = beforeQuality;
  }
}

} // namespace

SliverOutcome PerturbSlivers(TetMesh& mesh, std::vector<double>& density, const DensityField& rho,
  Triangulator& triangulator, const BoundaryGuard& guard, const SliverParameters& parameters, Visitor* visitor)
{
  const auto start = std::chrono::steady_clock::now();
  SliverOutcome outcome;
  const int nb = mesh.numberOfBoundaryPoints;
  const double bound = parameters.angleBound;
  Random random(parameters.randomSeed ^ 0x5bd1e995ULL);
  DihedralQuality quality = Measure(mesh);
  outcome.slivers = CountSlivers(mesh, quality, nb, bound, &outcome.lockedSlivers);
  const int initialSlivers = outcome.slivers;

  for (int round = 0; round < parameters.maxRounds && outcome.slivers > 0; ++round)
  {
    if (visitor)
    {
      // The round budget is rarely used up: the slivers removed say more
      // about how far the stage is.
      const double removed = 1.0 - static_cast<double>(outcome.slivers) / initialSlivers;
      visitor->OnProgress(std::max(static_cast<double>(round) / parameters.maxRounds, removed), "sliver perturbation");
    }
    if (visitor && visitor->ShouldAbort())
    {
      outcome.reason = StopReason::Aborted;
      break;
    }
    const RoundMoves moves = MoveSliverVertices(mesh, quality, guard, bound, round, random);
    ++outcome.rounds;
    if (moves.moved.empty())
    {
      break;
    }
    outcome.movesTried += static_cast<int>(moves.moved.size());
    SettleRound(mesh, quality, triangulator, moves, bound, outcome);
  }
  for (int v = nb; v < static_cast<int>(mesh.points.size()); ++v)
  {
    density[v] = rho.Evaluate(mesh.points[v]);
  }
  if (outcome.reason != StopReason::Aborted)
  {
    outcome.reason = outcome.slivers == 0 ? StopReason::Converged : StopReason::IterationLimit;
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

} // namespace odt

namespace odt
{

StageOutcome SliverPerturbationStage::Run(OptimizationState& state, const StageOutcome& previous)
{
  const MesherParameters& P = state.Parameters;
  SliverParameters sliver;
  sliver.angleBound = P.sliverAngleBound;
  sliver.maxRounds = this->Rounds;
  sliver.randomSeed = P.randomSeed;
  StageVisitor progress(state, this->PlannedIterations());
  IncrementalTriangulator* incremental = state.Tri.GetIncremental();
  const SliverOutcome s = incremental
    ? PerturbSliversLocally(
        state.Mesh, state.PointDensity, state.Density, *incremental, state.Guard, sliver, &progress)
    : PerturbSlivers(state.Mesh, state.PointDensity, state.Density, state.Tri, state.Guard, sliver, &progress);
  MesherResult& result = state.Result;
  result.sliverRounds = s.rounds;
  result.sliverMovesKept = s.movesKept;
  result.slivers = s.slivers;
  result.lockedSlivers = s.lockedSlivers;
  result.sliverSeconds = s.seconds;
  StageOutcome outcome = previous;
  outcome.reason = s.reason;
  outcome.iterations = s.rounds;
  outcome.energy = MeshEnergy(state.Mesh.points, state.Mesh.tets, state.PointDensity);
  return outcome;
}

} // namespace odt
