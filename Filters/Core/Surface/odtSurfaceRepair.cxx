// SPDX-License-Identifier: BSD-3-Clause
#include "odtSurfaceRepair.h"

#include "odtConstants.h"
#include "odtGeometry.h"
#include "odtSurfaceCheck.h"
#include "odtTriangleGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <unordered_map>
#include <utility>

namespace odt
{

namespace
{

/// The smallest angle a collapse may leave in a triangle (1°): well above
/// the check's near-zero area, so that a repair never hands the volume
/// mesher a needle in place of an intersection.
constexpr double MinimumRepairAngle = Pi / 180.0;
/// Cells per axis of the round's triangle grid, at most.
constexpr int MaximumGridCells = 256;
/// The tidy-up works on triangles with an angle below this: the bound of
/// the remesher's own last pass (odtSurfaceRemesher.cxx, CleanUp), so that
/// the repaired spots end as the rest of the surface does.
constexpr double TidyAngle = 34.0 * Pi / 180.0;
/// ... within this many rings of edges of a vertex the repair moved.
constexpr int TidyRings = 2;
/// A tidy-up operation must raise the smallest angle around it by this
/// much (radians, 0.1°): rounding is not progress, and the rounds end.
constexpr double TidyGain = 0.1 * Pi / 180.0;
/// A collapse may turn a triangle by up to 30° (cos 30°), or more when it
/// then faces the stars' normal more closely, within 60° (cos 60°): the
/// remesher's collapse rule (CollapseAllowed).
constexpr double TurnCosine = 0.8660254037844387;
constexpr double SheetCosine = 0.5;
/// A flip's two new triangles face within 45° of the old pair's normal
/// (the remesher's flip rule) and bend against each other by no more than
/// the old pair did, or 30°.
constexpr double FlipFacingCosine = 0.7071067811865476;
constexpr double FlipBendCosine = 0.8660254037844387;
/// The longest edge a collapse may make, relative to the target length
/// (the remesher's last pass allows 1.6·L).
constexpr double TidyLongestEdge = 1.6;

class Repairer
{
public:
  Repairer(SurfaceMesh& surface, std::vector<int>& patch, const std::vector<char>& removable)
    : S(surface)
    , Patch(patch)
    , Removable(removable)
    , Repaired(surface.points.size(), 0)
  {
  }

  /// Per vertex: a vertex of a triangle the repair changed.
  const std::vector<char>& RepairedVertices() const { return this->Repaired; }

  /// One round of collapses around the triangles of `defects`; how many.
  int Round(const SurfaceDefects& defects)
  {
    this->Prepare();
    std::vector<int> bad = defects.degenerateTriangles;
    for (const auto& pair : defects.intersectingPairs)
    {
      bad.push_back(pair[0]);
      bad.push_back(pair[1]);
    }
    struct Candidate
    {
      double length;
      int u, v;
      bool operator<(const Candidate& o) const
      {
        return this->length < o.length || (this->length == o.length && (this->u < o.u || (this->u == o.u && this->v < o.v)));
      }
    };
    std::vector<Candidate> candidates;
    for (int t : bad)
    {
      for (int u : this->S.triangles[t])
      {
        if (this->IsRemovable(u))
        {
          for (int v : this->Neighbours(u))
          {
            candidates.push_back({ (this->S.points[u] - this->S.points[v]).norm(), u, v });
          }
        }
      }
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end(),
                       [](const Candidate& a, const Candidate& b) { return a.u == b.u && a.v == b.v; }),
      candidates.end());
    int collapses = 0;
    for (const Candidate& c : candidates)
    {
      if (!this->Touched[c.u] && !this->Touched[c.v] && this->TryCollapse(c.u, c.v))
      {
        ++collapses;
      }
    }
    // Where no collapse helps, an edge flip may.
    for (int t : bad)
    {
      for (int i = 0; i < 3 && !this->Dead[t]; ++i)
      {
        const int a = this->S.triangles[t][i], b = this->S.triangles[t][(i + 1) % 3];
        if (!this->Touched[a] && !this->Touched[b] && this->TryFlip(a, b))
        {
          ++collapses;
        }
      }
    }
    this->RemoveDead();
    return collapses;
  }

  /**
   * Contracts every cluster of MergeablePin vertices (connected through
   * edges shorter than PinLinkFraction·L) into its vertex nearest the
   * cluster's centroid (TryContract), in one checked operation per cluster: where three
   * or more pins lie together, every single collapse between them fails the
   * link condition or leaves a needle against a third pin. How many.
   */
  int ContractPinClusters(const SurfaceSizing& size)
  {
    this->Prepare();
    const int nv = static_cast<int>(this->S.points.size());
    std::vector<int> cluster(nv, -1);
    std::vector<std::vector<int>> clusters;
    for (int seed = 0; seed < nv; ++seed)
    {
      if (this->Freedom(seed) != MergeablePin || cluster[seed] >= 0)
      {
        continue;
      }
      std::vector<int> members{ seed };
      cluster[seed] = static_cast<int>(clusters.size());
      for (std::size_t i = 0; i < members.size(); ++i)
      {
        for (int y : this->Neighbours(members[i]))
        {
          const Vec3 mid = 0.5 * (this->S.points[members[i]] + this->S.points[y]);
          if (cluster[y] < 0 && this->Freedom(y) == MergeablePin &&
            this->EdgeLength(members[i], y) < PinLinkFraction * size(mid))
          {
            cluster[y] = cluster[seed];
            members.push_back(y);
          }
        }
      }
      std::sort(members.begin(), members.end());
      clusters.push_back(std::move(members));
    }
    int contracted = 0;
    for (const std::vector<int>& members : clusters)
    {
      contracted += members.size() > 2 && this->TryContract(members, size);
    }
    this->RemoveDead();
    return contracted;
  }

  /**
   * One round of the tidy-up (TidyRepairedSurface) on the triangles with an
   * angle below TidyAngle that have a vertex in `region`, worst first: a
   * move of its vertices, else a flip, else a collapse; how many were done.
   */
  int TidyRound(const std::vector<char>& region, const SurfaceProjection& project, const SurfaceSizing& size)
  {
    this->Prepare();
    std::vector<std::pair<double, int>> bad;
    for (int t = 0; t < static_cast<int>(this->S.triangles.size()); ++t)
    {
      const Triangle& tri = this->S.triangles[t];
      const double angle = this->TriangleMinAngle(tri);
      if (angle < TidyAngle && (region[tri[0]] || region[tri[1]] || region[tri[2]]))
      {
        bad.push_back({ angle, t });
      }
    }
    std::sort(bad.begin(), bad.end());
    int operations = 0;
    for (const auto& [angle, t] : bad)
    {
      if (this->Dead[t])
      {
        continue;
      }
      const Triangle tri = this->S.triangles[t];
      // A move keeps the connectivity: it goes first.
      bool moved = false;
      for (int v : tri)
      {
        if (!this->Touched[v] && this->IsRemovable(v) && this->TryTidyMove(v, project))
        {
          moved = true;
          ++operations;
        }
      }
      if (moved || this->TriangleMinAngle(tri) >= TidyAngle)
      {
        continue;
      }
      // The edge opposite the largest angle (a cap's), then the shortest (a needle's).
      int widest = 0, shortest = 0;
      for (int i = 1; i < 3; ++i)
      {
        if (this->CornerAngle(tri, i) > this->CornerAngle(tri, widest))
        {
          widest = i;
        }
        if (this->EdgeLength(tri[i], tri[(i + 1) % 3]) < this->EdgeLength(tri[shortest], tri[(shortest + 1) % 3]))
        {
          shortest = i;
        }
      }
      const int a = tri[(widest + 1) % 3], b = tri[(widest + 2) % 3];
      if (!this->Touched[a] && !this->Touched[b] && (this->IsRemovable(a) || this->IsRemovable(b) || this->IsPinEdge(a, b)) &&
        this->TryTidyFlip(a, b))
      {
        ++operations;
        continue;
      }
      const int p = tri[shortest], q = tri[(shortest + 1) % 3];
      if (!this->Touched[p] && !this->Touched[q] &&
        (this->TryTidyCollapse(p, q, size) || this->TryTidyCollapse(q, p, size)))
      {
        ++operations;
      }
    }
    this->RemoveDead();
    return operations;
  }

  int TidyFlips = 0, TidyCollapses = 0, TidyMoves = 0;

private:
  SurfaceMesh& S;
  std::vector<int>& Patch;
  const std::vector<char>& Removable;
  std::vector<char> Repaired;
  std::vector<std::vector<int>> VT; ///< per vertex: its triangles (dead ones included)
  std::vector<char> Dead;           ///< per triangle
  std::vector<char> Touched;        ///< per vertex: next to a collapse of this round
  std::vector<int> Changed;         ///< triangles moved this round (not where the grid has them)
  TriangleGrid Grid;

  void Prepare()
  {
    const std::size_t nv = this->S.points.size(), nt = this->S.triangles.size();
    this->VT.assign(nv, {});
    for (std::size_t t = 0; t < nt; ++t)
    {
      for (int v : this->S.triangles[t])
      {
        this->VT[v].push_back(static_cast<int>(t));
      }
    }
    this->Dead.assign(nt, 0);
    this->Touched.assign(nv, 0);
    this->Changed.clear();
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    double edges = 0.0;
    for (const Triangle& t : this->S.triangles)
    {
      for (int i = 0; i < 3; ++i)
      {
        lo = lo.cwiseMin(this->S.points[t[i]]);
        hi = hi.cwiseMax(this->S.points[t[i]]);
        edges += (this->S.points[t[i]] - this->S.points[t[(i + 1) % 3]]).norm();
      }
    }
    const double extent = (hi - lo).maxCoeff();
    const double cell = std::max({ edges / std::max<std::size_t>(1, 3 * nt), extent / MaximumGridCells, 1e-300 });
    std::array<int, 3> dims;
    for (int k = 0; k < 3; ++k)
    {
      dims[k] = std::clamp(static_cast<int>(std::ceil((hi[k] - lo[k]) / cell)), 1, MaximumGridCells);
    }
    this->Grid = TriangleGrid(this->S.points, this->S.triangles, lo, cell, dims);
  }

  /// The vertices sharing a live triangle with v, sorted.
  std::vector<int> Neighbours(int v) const
  {
    std::vector<int> n;
    for (int t : this->VT[v])
    {
      for (int x : this->Dead[t] ? Triangle{ v, v, v } : this->S.triangles[t])
      {
        if (x != v)
        {
          n.push_back(x);
        }
      }
    }
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    return n;
  }

  int Valence(int v) const
  {
    int n = 0;
    for (int t : this->VT[v])
    {
      n += !this->Dead[t];
    }
    return n;
  }

  /// How many live triangles, other than those of `excluded`, `tri` meets
  /// improperly (`tri` need not be in the surface).
  int Crossings(const Triangle& tri, const std::vector<int>& excluded) const
  {
    Vec3 lo = this->S.points[tri[0]], hi = lo;
    for (int v : tri)
    {
      lo = lo.cwiseMin(this->S.points[v]);
      hi = hi.cwiseMax(this->S.points[v]);
    }
    std::vector<int> hits;
    auto test = [&](int t) {
      if (this->Dead[t] || std::find(excluded.begin(), excluded.end(), t) != excluded.end() ||
        std::find(hits.begin(), hits.end(), t) != hits.end())
      {
        return;
      }
      if (TrianglesIntersectImproperly(this->S.points, tri, this->S.triangles[t]))
      {
        hits.push_back(t);
      }
    };
    this->Grid.ForEachInBox(lo, hi, test);
    for (int t : this->Changed)
    {
      test(t);
    }
    return static_cast<int>(hits.size());
  }

  /// Improperly meeting pairs among `tris`.
  int CrossingsAmong(const std::vector<Triangle>& tris) const
  {
    int n = 0;
    for (std::size_t i = 0; i < tris.size(); ++i)
    {
      for (std::size_t j = i + 1; j < tris.size(); ++j)
      {
        n += TrianglesIntersectImproperly(this->S.points, tris[i], tris[j]);
      }
    }
    return n;
  }

  /**
   * Merges the vertices of `members` into their hub (see below) if
   * their stars form a disk (2·(n − 1) triangles die, the rest keeps one
   * member each and closes one simple fan around the kept vertex), the new
   * triangles' smallest angle is above the old stars' by TidyGain, none
   * turns away (the tidy collapse's rule), no edge longer than
   * TidyLongestEdge·L is made and nothing crosses.
   */
  bool TryContract(const std::vector<int>& members, const SurfaceSizing& size)
  {
    for (int m : members)
    {
      if (this->Touched[m])
      {
        return false;
      }
    }
    auto member = [&](int x) { return std::binary_search(members.begin(), members.end(), x); };
    Vec3 centroid = Vec3::Zero();
    for (int m : members)
    {
      centroid += this->S.points[m];
    }
    centroid /= static_cast<double>(members.size());
    // The hub (most neighbours in the cluster: a corner where the feature
    // edges meet), then the nearest to the centroid.
    auto links = [&](int m) {
      const std::vector<int> ring = this->Neighbours(m);
      return std::count_if(ring.begin(), ring.end(), member);
    };
    int kept = members[0];
    for (int m : members)
    {
      const auto lm = links(m), lk = links(kept);
      if (lm > lk || (lm == lk && (this->S.points[m] - centroid).norm() < (this->S.points[kept] - centroid).norm()))
      {
        kept = m;
      }
    }
    std::vector<int> around;
    for (int m : members)
    {
      for (int t : this->VT[m])
      {
        if (!this->Dead[t])
        {
          around.push_back(t);
        }
      }
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    Vec3 star = Vec3::Zero();
    double oldAngle = Pi;
    std::vector<int> replaced, dying;
    std::vector<Triangle> created;
    std::vector<std::pair<int, int>> fan; // the edge of each new triangle opposite the kept vertex
    for (int t : around)
    {
      const Triangle& tri = this->S.triangles[t];
      star += AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]);
      oldAngle = std::min(oldAngle, this->TriangleMinAngle(tri));
      int inside = 0, at = 0;
      for (int i = 0; i < 3; ++i)
      {
        if (member(tri[i]))
        {
          ++inside;
          at = i;
        }
      }
      replaced.push_back(t);
      if (inside > 1)
      {
        dying.push_back(t);
        continue;
      }
      Triangle next = tri;
      next[at] = kept;
      created.push_back(next);
      fan.push_back({ tri[(at + 1) % 3], tri[(at + 2) % 3] });
    }
    // A disk: 2·(n − 1) triangles die, and the fan's edges form one cycle.
    if (dying.size() != 2 * (members.size() - 1) || fan.size() < 3)
    {
      return false;
    }
    std::unordered_map<int, int> successor;
    for (const auto& [a, b] : fan)
    {
      if (member(a) || member(b) || !successor.emplace(a, b).second)
      {
        return false;
      }
    }
    int steps = 0;
    for (int x = fan[0].first;; ++steps)
    {
      const auto next = successor.find(x);
      if (next == successor.end() || steps > static_cast<int>(fan.size()))
      {
        return false;
      }
      x = next->second;
      if (x == fan[0].first)
      {
        break;
      }
    }
    if (steps + 1 != static_cast<int>(fan.size()))
    {
      return false;
    }
    // Edges from the kept vertex to the fan that already exist elsewhere
    // would be doubled.
    for (const auto& [a, b] : fan)
    {
      for (int t : this->VT[a])
      {
        if (!this->Dead[t] && !std::binary_search(around.begin(), around.end(), t))
        {
          const Triangle& tri = this->S.triangles[t];
          if (std::find(tri.begin(), tri.end(), kept) != tri.end())
          {
            return false;
          }
        }
      }
    }
    for (std::size_t i = 0; i < created.size(); ++i)
    {
      const Triangle& tri = created[i];
      const Vec3 after = AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]);
      const double towards = CosAngle(after, star);
      if (!(this->TriangleMinAngle(tri) > oldAngle + TidyGain) || towards < SheetCosine)
      {
        return false;
      }
      for (int x : { fan[i].first, fan[i].second })
      {
        if (this->EdgeLength(x, kept) > TidyLongestEdge * size(0.5 * (this->S.points[x] + this->S.points[kept])))
        {
          return false;
        }
      }
    }
    if (!this->CrossNothing(created, around))
    {
      return false;
    }
    this->ReplaceTriangles(kept, replaced, dying, created);
    for (int m : members)
    {
      this->Touched[m] = 1;
    }
    for (const auto& [a, b] : fan)
    {
      this->Touched[a] = this->Touched[b] = 1;
    }
    ++this->TidyCollapses;
    return true;
  }

  /// Merges u into v if the result is valid (see the file comment).
  bool TryCollapse(int u, int v)
  {
    const std::vector<int> nu = this->Neighbours(u), nv = this->Neighbours(v);
    if (!this->CollapseKeepsManifold(u, v, nu, nv))
    {
      return false;
    }
    const Vec3 star = this->StarAreaVector(u, v);
    std::vector<int> replaced, dying;
    std::vector<Triangle> before, created;
    int crossingsBefore = 0, crossingsAfter = 0;
    for (int t : this->VT[u])
    {
      if (this->Dead[t])
      {
        continue;
      }
      replaced.push_back(t);
      before.push_back(this->S.triangles[t]);
      crossingsBefore += this->Crossings(this->S.triangles[t], this->VT[u]);
      Triangle tri = this->S.triangles[t];
      if (std::find(tri.begin(), tri.end(), v) != tri.end())
      {
        dying.push_back(t);
        continue;
      }
      std::replace(tri.begin(), tri.end(), u, v);
      const Vec3 &a = this->S.points[tri[0]], &b = this->S.points[tri[1]], &c = this->S.points[tri[2]];
      if (MinAngle(a, b, c) < MinimumRepairAngle || !(AreaVector(a, b, c).dot(star) > 0.0))
      {
        return false;
      }
      created.push_back(tri);
    }
    for (const Triangle& tri : created)
    {
      crossingsAfter += this->Crossings(tri, this->VT[u]);
    }
    crossingsBefore += this->CrossingsAmong(before);
    crossingsAfter += this->CrossingsAmong(created);
    // Fewer crossings than before, none if there were none (a degenerate
    // triangle's repair): the total falls with every collapse.
    if (!(crossingsAfter < crossingsBefore || crossingsAfter == 0))
    {
      return false;
    }
    this->CommitCollapse(u, v, nu, nv, replaced, dying, created);
    for (const Triangle& tri : created)
    {
      for (int x : tri)
      {
        this->Repaired[x] = 1;
      }
    }
    return true;
  }

  /// The link condition of collapsing edge uv (nu, nv: the sorted
  /// neighbours): exactly two common neighbours, each keeping three
  /// triangles, and v keeping three.
  bool CollapseKeepsManifold(int u, int v, const std::vector<int>& nu, const std::vector<int>& nv) const
  {
    std::vector<int> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    return common.size() == 2 && this->Valence(common[0]) > 3 && this->Valence(common[1]) > 3 &&
      this->Valence(u) + this->Valence(v) - 4 >= 3;
  }

  /// The sum of the area vectors of the live triangles of u and of v (a
  /// triangle of both counts twice): the stars' normal direction.
  Vec3 StarAreaVector(int u, int v) const
  {
    Vec3 star = Vec3::Zero();
    for (int x : { u, v })
    {
      for (int t : this->VT[x])
      {
        if (!this->Dead[t])
        {
          const Triangle& tri = this->S.triangles[t];
          star += AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]);
        }
      }
    }
    return star;
  }

  /// The `dying` triangles of `replaced` die, the others become `created`
  /// in order and are listed as triangles of `kept`.
  void ReplaceTriangles(int kept, const std::vector<int>& replaced, const std::vector<int>& dying,
    const std::vector<Triangle>& created)
  {
    std::size_t next = 0;
    for (int t : replaced)
    {
      if (std::find(dying.begin(), dying.end(), t) != dying.end())
      {
        this->Dead[t] = 1;
        continue;
      }
      this->S.triangles[t] = created[next++];
      this->VT[kept].push_back(t);
      this->Changed.push_back(t);
    }
  }

  /// Merges u into v: the `dying` triangles of `replaced` (u's, those with
  /// v) die, the others become `created` in order; u, v and their
  /// neighbours are marked touched.
  void CommitCollapse(int u, int v, const std::vector<int>& nu, const std::vector<int>& nv,
    const std::vector<int>& replaced, const std::vector<int>& dying, const std::vector<Triangle>& created)
  {
    this->ReplaceTriangles(v, replaced, dying, created);
    this->Touched[u] = this->Touched[v] = 1;
    for (int x : nu)
    {
      this->Touched[x] = 1;
    }
    for (int x : nv)
    {
      this->Touched[x] = 1;
    }
  }

  /// Flips edge ab (its triangles (a, b, c) and (b, a, d) become (c, a, d)
  /// and (d, b, c)) if that leaves fewer crossings and no new edge twice.
  /// The two triangles of edge ab oriented as t0 = (a, b, c), t1 = (b, a,
  /// d), when ab can be flipped to cd: a manifold edge, a and b of valence
  /// above 3, c and d not already joined.
  struct EdgePair
  {
    int t0, t1, c, d;
  };
  bool FlippablePair(int a, int b, EdgePair& e)
  {
    std::vector<int> pair;
    for (int t : this->VT[a])
    {
      const Triangle& tri = this->S.triangles[t];
      if (!this->Dead[t] && std::find(tri.begin(), tri.end(), b) != tri.end())
      {
        pair.push_back(t);
      }
    }
    if (pair.size() != 2 || this->Valence(a) <= 3 || this->Valence(b) <= 3)
    {
      return false;
    }
    const auto follows = [&](int t, int x, int y) {
      const Triangle& tri = this->S.triangles[t];
      for (int i = 0; i < 3; ++i)
      {
        if (tri[i] == x && tri[(i + 1) % 3] == y)
        {
          return true;
        }
      }
      return false;
    };
    e.t0 = pair[0];
    e.t1 = pair[1];
    if (!follows(e.t0, a, b))
    {
      std::swap(e.t0, e.t1);
    }
    if (!follows(e.t0, a, b) || !follows(e.t1, b, a))
    {
      return false;
    }
    const auto third = [&](int t) {
      for (int x : this->S.triangles[t])
      {
        if (x != a && x != b)
        {
          return x;
        }
      }
      return -1;
    };
    e.c = third(e.t0);
    e.d = third(e.t1);
    const std::vector<int> nc = this->Neighbours(e.c);
    return e.c != e.d && !std::binary_search(nc.begin(), nc.end(), e.d);
  }

  bool TryFlip(int a, int b)
  {
    EdgePair e;
    if (!this->FlippablePair(a, b, e))
    {
      return false;
    }
    const int t0 = e.t0, t1 = e.t1, c = e.c, d = e.d;
    const std::vector<Triangle> before = { this->S.triangles[t0], this->S.triangles[t1] };
    const std::vector<Triangle> after = { Triangle{ c, a, d }, Triangle{ d, b, c } };
    for (const Triangle& tri : after)
    {
      if (MinAngle(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]) < MinimumRepairAngle)
      {
        return false;
      }
    }
    const std::vector<int> excluded = { t0, t1 };
    int crossingsBefore = this->CrossingsAmong(before), crossingsAfter = this->CrossingsAmong(after);
    for (std::size_t i = 0; i < 2; ++i)
    {
      crossingsBefore += this->Crossings(before[i], excluded);
      crossingsAfter += this->Crossings(after[i], excluded);
    }
    if (!(crossingsAfter < crossingsBefore))
    {
      return false;
    }
    this->CommitFlip(a, b, e, after);
    for (int x : { a, b, c, d })
    {
      this->Repaired[x] = 1;
    }
    return true;
  }

  /// Flips edge ab of `e` to cd: t0 and t1 become `after`; a, b, c and d
  /// are marked touched.
  void CommitFlip(int a, int b, const EdgePair& e, const std::vector<Triangle>& after)
  {
    this->S.triangles[e.t0] = after[0];
    this->S.triangles[e.t1] = after[1];
    this->VT[e.c].push_back(e.t1);
    this->VT[e.d].push_back(e.t0);
    this->VT[a].erase(std::remove(this->VT[a].begin(), this->VT[a].end(), e.t1), this->VT[a].end());
    this->VT[b].erase(std::remove(this->VT[b].begin(), this->VT[b].end(), e.t0), this->VT[b].end());
    this->Changed.push_back(e.t0);
    this->Changed.push_back(e.t1);
    for (int x : { a, b, e.c, e.d })
    {
      this->Touched[x] = 1;
    }
  }

  double TriangleMinAngle(const Triangle& t) const
  {
    return MinAngle(this->S.points[t[0]], this->S.points[t[1]], this->S.points[t[2]]);
  }

  /// The angle of triangle t at its corner i.
  double CornerAngle(const Triangle& t, int i) const
  {
    const Vec3& x = this->S.points[t[i]];
    return Angle(this->S.points[t[(i + 1) % 3]] - x, this->S.points[t[(i + 2) % 3]] - x);
  }

  SurfaceVertexFreedom Freedom(int v) const
  {
    return v < static_cast<int>(this->Removable.size()) ? static_cast<SurfaceVertexFreedom>(this->Removable[v])
                                                        : FixedVertex;
  }
  bool IsRemovable(int v) const { return this->Freedom(v) == RemovableVertex; }
  /// An edge between two fixed vertices of which one at least is a pin.
  bool IsPinEdge(int a, int b) const
  {
    return !this->IsRemovable(a) && !this->IsRemovable(b) &&
      (this->Freedom(a) == MergeablePin || this->Freedom(b) == MergeablePin);
  }
  /// u may be merged into v: u is removable, or a pin and v not removable.
  bool MayMerge(int u, int v) const
  {
    return this->IsRemovable(u) || (this->Freedom(u) == MergeablePin && !this->IsRemovable(v));
  }

  double EdgeLength(int a, int b) const { return (this->S.points[a] - this->S.points[b]).norm(); }

  /// The smallest angle of the live triangles around the vertices `xs`.
  double StarMinAngle(std::initializer_list<int> xs) const
  {
    double angle = Pi;
    for (int x : xs)
    {
      for (int t : this->VT[x])
      {
        if (!this->Dead[t])
        {
          angle = std::min(angle, this->TriangleMinAngle(this->S.triangles[t]));
        }
      }
    }
    return angle;
  }

  /// Whether the triangles `tris`, meant to replace those of `excluded`,
  /// cross none of the others nor each other.
  bool CrossNothing(const std::vector<Triangle>& tris, const std::vector<int>& excluded) const
  {
    for (const Triangle& tri : tris)
    {
      if (this->Crossings(tri, excluded) > 0)
      {
        return false;
      }
    }
    return this->CrossingsAmong(tris) == 0;
  }

  /// Flips edge ab (as TryFlip) if that raises the pair's smallest angle by
  /// TidyGain, the new triangles face the old pair's side (within 45°) and
  /// bend no more than the old pair (or 30°), and they cross nothing.
  bool TryTidyFlip(int a, int b)
  {
    EdgePair e;
    // Patches meet at feature edges, which stay.
    if (!this->FlippablePair(a, b, e) || (!this->Patch.empty() && this->Patch[e.t0] != this->Patch[e.t1] && !this->IsPinEdge(a, b)))
    {
      return false;
    }
    const int t0 = e.t0, t1 = e.t1, c = e.c, d = e.d;
    const std::vector<Triangle> after = { Triangle{ c, a, d }, Triangle{ d, b, c } };
    const double oldAngle = std::min(this->TriangleMinAngle(this->S.triangles[t0]), this->TriangleMinAngle(this->S.triangles[t1]));
    const double newAngle = std::min(this->TriangleMinAngle(after[0]), this->TriangleMinAngle(after[1]));
    const Vec3& xa = this->S.points[a];
    const Vec3& xb = this->S.points[b];
    const Vec3& xc = this->S.points[c];
    const Vec3& xd = this->S.points[d];
    const Vec3 n0 = AreaVector(xa, xb, xc), n1 = AreaVector(xb, xa, xd);
    const Vec3 m0 = AreaVector(xc, xa, xd), m1 = AreaVector(xd, xb, xc);
    if (!(newAngle > oldAngle + TidyGain) || CosAngle(m0, n0 + n1) < FlipFacingCosine ||
      CosAngle(m1, n0 + n1) < FlipFacingCosine || CosAngle(m0, m1) < std::min(CosAngle(n0, n1), FlipBendCosine) ||
      !this->CrossNothing(after, { t0, t1 }))
    {
      return false;
    }
    this->CommitFlip(a, b, e, after);
    ++this->TidyFlips;
    return true;
  }

  /// Merges u into v if MayMerge(u, v), the link condition holds, the
  /// smallest angle of the two stars rises by TidyGain, no triangle turns
  /// away (the remesher's rule), no edge longer than TidyLongestEdge·L is
  /// made and the new triangles cross nothing.
  bool TryTidyCollapse(int u, int v, const SurfaceSizing& size)
  {
    if (!this->MayMerge(u, v))
    {
      return false;
    }
    const std::vector<int> nu = this->Neighbours(u), nv = this->Neighbours(v);
    if (!this->CollapseKeepsManifold(u, v, nu, nv))
    {
      return false;
    }
    for (int x : nu)
    {
      if (x != v && this->EdgeLength(x, v) > TidyLongestEdge * size(0.5 * (this->S.points[x] + this->S.points[v])))
      {
        return false;
      }
    }
    const Vec3 star = this->StarAreaVector(u, v);
    const double oldAngle = this->StarMinAngle({ u, v });
    std::vector<int> replaced, dying;
    std::vector<Triangle> created;
    for (int t : this->VT[u])
    {
      if (this->Dead[t])
      {
        continue;
      }
      replaced.push_back(t);
      Triangle tri = this->S.triangles[t];
      if (std::find(tri.begin(), tri.end(), v) != tri.end())
      {
        dying.push_back(t);
        continue;
      }
      const Vec3 before = AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]);
      std::replace(tri.begin(), tri.end(), u, v);
      const Vec3 after = AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]);
      const double towards = CosAngle(after, star);
      if (!(this->TriangleMinAngle(tri) > oldAngle + TidyGain) ||
        !(CosAngle(before, after) > TurnCosine || (towards >= SheetCosine && towards > CosAngle(before, star))))
      {
        return false;
      }
      created.push_back(tri);
    }
    // v's own triangles stay; they must not be what holds the angle down.
    for (int t : this->VT[v])
    {
      if (!this->Dead[t] && std::find(replaced.begin(), replaced.end(), t) == replaced.end() &&
        !(this->TriangleMinAngle(this->S.triangles[t]) > oldAngle + TidyGain))
      {
        return false;
      }
    }
    if (!this->CrossNothing(created, this->VT[u]))
    {
      return false;
    }
    this->CommitCollapse(u, v, nu, nv, replaced, dying, created);
    ++this->TidyCollapses;
    return true;
  }

  /// Moves v towards the centroid of its barycentric dual cell, in its
  /// tangent plane, then onto the input by `project` (the whole step, else
  /// half of it), if its star's smallest angle rises by TidyGain, no
  /// triangle turns by more than 30° and the star crosses nothing.
  bool TryTidyMove(int v, const SurfaceProjection& project)
  {
    std::vector<int> star;
    Vec3 g = Vec3::Zero(), n = Vec3::Zero();
    double mass = 0.0;
    for (int t : this->VT[v])
    {
      if (this->Dead[t])
      {
        continue;
      }
      star.push_back(t);
      const Triangle& tri = this->S.triangles[t];
      const Vec3 area = AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]);
      const Vec3 centroid = (this->S.points[tri[0]] + this->S.points[tri[1]] + this->S.points[tri[2]]) / 3.0;
      // The part of t in v's dual cell: area |t|/3, centroid (22v + 7a + 7b)/36.
      g += area.norm() * (15.0 * this->S.points[v] + 21.0 * centroid) / 36.0;
      mass += area.norm();
      n += area;
    }
    if (star.empty() || !(mass > 0.0) || !(n.norm() > 0.0))
    {
      return false;
    }
    n.normalize();
    const int patch = this->Patch.empty() ? -1 : this->Patch[star[0]];
    const Vec3 x = this->S.points[v];
    Vec3 d = g / mass - x;
    d -= n.dot(d) * n;
    const double oldAngle = this->StarMinAngle({ v });
    std::vector<Vec3> before;
    std::vector<Triangle> tris;
    for (int t : star)
    {
      const Triangle& tri = this->S.triangles[t];
      before.push_back(AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]));
      tris.push_back(tri);
    }
    for (double step : { 1.0, 0.5 })
    {
      this->S.points[v] = project(patch, x + step * d, n);
      bool ok = true;
      for (std::size_t i = 0; ok && i < star.size(); ++i)
      {
        const Triangle& tri = tris[i];
        const Vec3 after = AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]);
        ok = CosAngle(before[i], after) > TurnCosine && this->TriangleMinAngle(tri) > oldAngle + TidyGain;
      }
      if (ok && this->CrossNothing(tris, star))
      {
        for (int t : star)
        {
          this->Changed.push_back(t);
        }
        this->Touched[v] = 1;
        for (int y : this->Neighbours(v))
        {
          this->Touched[y] = 1;
        }
        ++this->TidyMoves;
        return true;
      }
    }
    this->S.points[v] = x;
    return false;
  }

  void RemoveDead()
  {
    std::vector<Triangle> tris;
    std::vector<int> patch;
    for (std::size_t t = 0; t < this->S.triangles.size(); ++t)
    {
      if (!this->Dead[t])
      {
        tris.push_back(this->S.triangles[t]);
        if (!this->Patch.empty())
        {
          patch.push_back(this->Patch[t]);
        }
      }
    }
    this->S.triangles.swap(tris);
    if (!this->Patch.empty())
    {
      this->Patch.swap(patch);
    }
  }
};

/// Drops the vertices no triangle uses, keeping the order of the others;
/// per vertex left, the one it was.
std::vector<int> DropUnusedVertices(SurfaceMesh& surface)
{
  std::vector<int> index(surface.points.size(), -1), kept;
  for (const Triangle& t : surface.triangles)
  {
    for (int v : t)
    {
      index[v] = 0;
    }
  }
  std::vector<Vec3> points;
  for (std::size_t v = 0; v < surface.points.size(); ++v)
  {
    if (index[v] == 0)
    {
      index[v] = static_cast<int>(points.size());
      points.push_back(surface.points[v]);
      kept.push_back(static_cast<int>(v));
    }
  }
  for (Triangle& t : surface.triangles)
  {
    for (int& v : t)
    {
      v = index[v];
    }
  }
  surface.points.swap(points);
  return kept;
}

} // namespace

SurfaceRepairResult RepairSurfaceDefects(SurfaceMesh& surface, std::vector<int>& trianglePatch,
  const std::vector<char>& removable, int maximumRounds)
{
  SurfaceRepairResult result;
  Repairer repairer(surface, trianglePatch, removable);
  for (;;)
  {
    const SurfaceDefects defects = FindSurfaceDefects(surface);
    ++result.rounds;
    if (defects.degenerateTriangles.empty() && defects.selfIntersections == 0)
    {
      result.clean = true;
      break;
    }
    if (result.rounds > maximumRounds)
    {
      break;
    }
    const int collapses = repairer.Round(defects);
    result.collapses += collapses;
    if (collapses == 0)
    {
      break;
    }
  }
  result.keptVertices = DropUnusedVertices(surface);
  for (int v : result.keptVertices)
  {
    result.repaired.push_back(repairer.RepairedVertices()[v]);
  }
  return result;
}

SurfaceTidyResult TidyRepairedSurface(SurfaceMesh& surface, std::vector<int>& trianglePatch,
  const std::vector<char>& removable, const std::vector<char>& region, const SurfaceProjection& project,
  const SurfaceSizing& size, int maximumRounds)
{
  SurfaceTidyResult result;
  // The region: the vertices marked, and those within TidyRings edges of them.
  std::vector<char> grown = region;
  grown.resize(surface.points.size(), 0);
  for (int ring = 0; ring < TidyRings; ++ring)
  {
    std::vector<char> next = grown;
    for (const Triangle& t : surface.triangles)
    {
      if (grown[t[0]] || grown[t[1]] || grown[t[2]])
      {
        next[t[0]] = next[t[1]] = next[t[2]] = 1;
      }
    }
    grown.swap(next);
  }
  Repairer repairer(surface, trianglePatch, removable);
  repairer.ContractPinClusters(size);
  while (result.rounds < maximumRounds)
  {
    ++result.rounds;
    if (repairer.TidyRound(grown, project, size) == 0)
    {
      break;
    }
  }
  result.flips = repairer.TidyFlips;
  result.collapses = repairer.TidyCollapses;
  result.moves = repairer.TidyMoves;
  result.keptVertices = DropUnusedVertices(surface);
  return result;
}

} // namespace odt
