// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSurfaceEditor.h
 * @brief Internal to odtSurfaceRepair.cxx and odtSurfaceTidy.cxx: a closed
 *        triangle surface edited in place by checked local operations
 *        (collapses, flips, moves), with its adjacency, the exact crossing
 *        test against a grid of its triangles, and the commits they share.
 *
 * Triangles are only marked dead during a round (RemoveDead drops them at
 * its end); a round works on an independent set of vertices (Touched), and
 * the triangles it changed (Changed) are tested for crossings besides those
 * the grid made at the round's start (Prepare) holds.
 */
#ifndef odtSurfaceEditor_h
#define odtSurfaceEditor_h

#include "odtConstants.h"
#include "odtGeometry.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceRepair.h"
#include "odtTriangleGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <vector>

namespace odt
{
namespace surface_edit
{

/// Cells per axis of the round's triangle grid, at most.
constexpr int MaximumGridCells = 256;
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

/// The surface, its adjacency and the checks and commits of the repair's
/// and the tidy-up's operations; `removable` per vertex as in
/// odtSurfaceRepair.h (SurfaceVertexFreedom).
class SurfaceEditor
{
public:
  SurfaceEditor(SurfaceMesh& surface, std::vector<int>& patch, const std::vector<char>& removable)
    : S(surface)
    , Patch(patch)
    , Removable(removable)
    , Repaired(surface.points.size(), 0)
  {
  }

  /// Per vertex: a vertex of a triangle the repair changed.
  const std::vector<char>& RepairedVertices() const { return this->Repaired; }

protected:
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
inline std::vector<int> DropUnusedVertices(SurfaceMesh& surface)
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

} // namespace surface_edit
} // namespace odt

#endif
