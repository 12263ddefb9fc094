// SPDX-License-Identifier: BSD-3-Clause
#include "odtSurfaceRepair.h"

#include "odtConstants.h"
#include "odtGeometry.h"
#include "odtSurfaceCheck.h"
#include "odtTriangleGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

class Repairer
{
public:
  Repairer(SurfaceMesh& surface, std::vector<int>& patch, const std::vector<char>& removable)
    : S(surface)
    , Patch(patch)
    , Removable(removable)
  {
  }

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
        if (u < static_cast<int>(this->Removable.size()) && this->Removable[u])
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

private:
  SurfaceMesh& S;
  std::vector<int>& Patch;
  const std::vector<char>& Removable;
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

  /// Merges u into v if the result is valid (see the file comment).
  bool TryCollapse(int u, int v)
  {
    const std::vector<int> nu = this->Neighbours(u), nv = this->Neighbours(v);
    std::vector<int> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    // Link condition; the two common neighbours and v keep three triangles.
    if (common.size() != 2 || this->Valence(common[0]) <= 3 || this->Valence(common[1]) <= 3 ||
      this->Valence(u) + this->Valence(v) - 4 < 3)
    {
      return false;
    }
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
    std::size_t next = 0;
    for (int t : replaced)
    {
      if (std::find(dying.begin(), dying.end(), t) != dying.end())
      {
        this->Dead[t] = 1;
        continue;
      }
      this->S.triangles[t] = created[next++];
      this->VT[v].push_back(t);
      this->Changed.push_back(t);
    }
    this->Touched[u] = this->Touched[v] = 1;
    for (int x : nu)
    {
      this->Touched[x] = 1;
    }
    for (int x : nv)
    {
      this->Touched[x] = 1;
    }
    return true;
  }

  /// Flips edge ab (its triangles (a, b, c) and (b, a, d) become (c, a, d)
  /// and (d, b, c)) if that leaves fewer crossings and no new edge twice.
  bool TryFlip(int a, int b)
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
    // Orient: t0 = (a, b, c), t1 = (b, a, d).
    int t0 = pair[0], t1 = pair[1];
    auto follows = [&](int t, int x, int y) {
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
    if (!follows(t0, a, b))
    {
      std::swap(t0, t1);
    }
    if (!follows(t0, a, b) || !follows(t1, b, a))
    {
      return false;
    }
    auto third = [&](int t) {
      for (int x : this->S.triangles[t])
      {
        if (x != a && x != b)
        {
          return x;
        }
      }
      return -1;
    };
    const int c = third(t0), d = third(t1);
    const std::vector<int> nc = this->Neighbours(c);
    if (c == d || std::binary_search(nc.begin(), nc.end(), d))
    {
      return false;
    }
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
    this->S.triangles[t0] = after[0];
    this->S.triangles[t1] = after[1];
    this->VT[c].push_back(t1);
    this->VT[d].push_back(t0);
    this->VT[a].erase(std::remove(this->VT[a].begin(), this->VT[a].end(), t1), this->VT[a].end());
    this->VT[b].erase(std::remove(this->VT[b].begin(), this->VT[b].end(), t0), this->VT[b].end());
    this->Changed.push_back(t0);
    this->Changed.push_back(t1);
    for (int x : { a, b, c, d })
    {
      this->Touched[x] = 1;
    }
    return true;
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
  // Drop the vertices merged away, keeping the order of the others.
  std::vector<int> index(surface.points.size(), -1);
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
      result.keptVertices.push_back(static_cast<int>(v));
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
  return result;
}

} // namespace odt
