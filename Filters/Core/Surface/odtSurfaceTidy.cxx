// SPDX-License-Identifier: BSD-3-Clause
// TidyRepairedSurface (odtSurfaceRepair.h): raises the smallest angles of a
// repaired surface by checked moves, flips and collapses, and merges the
// pins (MergeablePin) that lie far closer together than the size.
#include "odtSurfaceRepair.h"

#include "odtSurfaceEditor.h"

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <utility>
#include <vector>

namespace odt
{

namespace
{

using namespace surface_edit;

/// The tidy-up works on triangles with an angle below this: the bound of
/// the remesher's own last pass (CleanUp's collapses, in
/// odtRemesherCollapse.cxx), so that the repaired spots end as the rest of
/// the surface does.
constexpr double TidyAngle = 34.0 * Pi / 180.0;
/// ... within this many rings of edges of a vertex the repair moved.
constexpr int TidyRings = 2;
/// A tidy-up operation must raise the smallest angle around it by this
/// much (radians, 0.1°): rounding is not progress, and the rounds end.
constexpr double TidyGain = 0.1 * Pi / 180.0;
/// The longest edge a collapse may make, relative to the target length
/// (the remesher's last pass allows 1.6·L).
constexpr double TidyLongestEdge = 1.6;

/// The tidy-up's operations (see odtSurfaceRepair.h).
class Tidier : public SurfaceEditor
{
public:
  using SurfaceEditor::SurfaceEditor;

  /**
   * Contracts every cluster of three or more MergeablePin vertices
   * (connected through edges shorter than PinLinkFraction·L) into its hub
   * (TryContract), in one checked operation per cluster: where three or more
   * pins lie together, every single collapse between them fails the link
   * condition or leaves a needle against a third pin. How many.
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
  /**
   * Merges the vertices of `members` (sorted) into their hub (ClusterHub)
   * if their stars form a disk (FanClosesDisk), the new triangles' smallest
   * angle is above the old stars' by TidyGain, each faces within 60° of the
   * stars' summed normal, no edge longer than TidyLongestEdge·L is made and
   * nothing crosses.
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
    const int kept = this->ClusterHub(members);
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
    if (dying.size() != 2 * (members.size() - 1) || !FanClosesDisk(fan, member))
    {
      return false;
    }
    for (std::size_t i = 0; i < created.size(); ++i)
    {
      const Triangle& tri = created[i];
      const Vec3 after = AreaVector(this->S.points[tri[0]], this->S.points[tri[1]], this->S.points[tri[2]]);
      if (!(this->TriangleMinAngle(tri) > oldAngle + TidyGain) || CosAngle(after, star) < SheetCosine)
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

  /// The member of `members` (sorted) with most neighbours among them (a
  /// corner where feature edges meet), of those the nearest to their
  /// centroid, of those the first.
  int ClusterHub(const std::vector<int>& members) const
  {
    Vec3 centroid = Vec3::Zero();
    for (int m : members)
    {
      centroid += this->S.points[m];
    }
    centroid /= static_cast<double>(members.size());
    int hub = -1;
    std::ptrdiff_t hubLinks = -1;
    double hubDistance = 0.0;
    for (int m : members)
    {
      const std::vector<int> ring = this->Neighbours(m);
      const std::ptrdiff_t links = std::count_if(ring.begin(), ring.end(),
        [&](int x) { return std::binary_search(members.begin(), members.end(), x); });
      const double distance = (this->S.points[m] - centroid).norm();
      if (links > hubLinks || (links == hubLinks && distance < hubDistance))
      {
        hub = m;
        hubLinks = links;
        hubDistance = distance;
      }
    }
    return hub;
  }

  /// Whether the edges `fan` (each opposite the kept vertex in its new
  /// triangle) form one simple cycle through vertices outside the cluster:
  /// then the new triangles close a disk around the kept vertex. (Every
  /// triangle with a member is replaced, so no edge from the kept vertex to
  /// the cycle exists elsewhere.)
  template <typename Member>
  static bool FanClosesDisk(const std::vector<std::pair<int, int>>& fan, const Member& member)
  {
    if (fan.size() < 3)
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
    std::size_t steps = 1;
    for (int x = successor[fan[0].first]; x != fan[0].first; ++steps)
    {
      const auto next = successor.find(x);
      if (next == successor.end() || steps > fan.size())
      {
        return false;
      }
      x = next->second;
    }
    return steps == fan.size();
  }

  /// Flips edge ab (as TryFlip) if that raises the pair's smallest angle by
  /// TidyGain, the new triangles face the old pair's side (within 45°) and
  /// bend no more than the old pair (or 30°), and they cross nothing.
  bool TryTidyFlip(int a, int b)
  {
    EdgePair e;
    // Patches meet at feature edges, which stay.
    if (!this->FlippablePair(a, b, e) ||
      (!this->Patch.empty() && this->Patch[e.t0] != this->Patch[e.t1] && !this->IsPinEdge(a, b)))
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
};

} // namespace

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
  Tidier tidier(surface, trianglePatch, removable);
  tidier.ContractPinClusters(size);
  while (result.rounds < maximumRounds)
  {
    ++result.rounds;
    if (tidier.TidyRound(grown, project, size) == 0)
    {
      break;
    }
  }
  result.flips = tidier.TidyFlips;
  result.collapses = tidier.TidyCollapses;
  result.moves = tidier.TidyMoves;
  result.keptVertices = DropUnusedVertices(surface);
  return result;
}

} // namespace odt
