// SPDX-License-Identifier: BSD-3-Clause
#include "odtSurfaceRepair.h"

#include "odtSurfaceEditor.h"

#include <algorithm>
#include <vector>

namespace odt
{

namespace
{

using namespace surface_edit;

/// The smallest angle a collapse may leave in a triangle (1°): well above
/// the check's near-zero area, so that a repair never hands the volume
/// mesher a needle in place of an intersection.
constexpr double MinimumRepairAngle = Pi / 180.0;

/// The repair's operations (see odtSurfaceRepair.h): collapses, else flips,
/// that lower the number of crossings.
class Repairer : public SurfaceEditor
{
public:
  using SurfaceEditor::SurfaceEditor;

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

private:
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
    // The cheap tests (angles, facing) first, for every new triangle; the
    // crossing counts, exact and so slow near degenerate triangles, only for
    // a collapse that passes them.
    for (int t : this->VT[u])
    {
      if (this->Dead[t])
      {
        continue;
      }
      replaced.push_back(t);
      before.push_back(this->S.triangles[t]);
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
    int crossingsAfter = this->CrossingsAmong(created);
    for (const Triangle& tri : created)
    {
      crossingsAfter += this->Crossings(tri, this->VT[u]);
    }
    // Fewer crossings than before, none if there were none (a degenerate
    // triangle's repair): the total falls with every collapse. With none
    // after, the count before does not matter.
    if (crossingsAfter > 0)
    {
      int crossingsBefore = this->CrossingsAmong(before);
      for (const Triangle& tri : before)
      {
        crossingsBefore += this->Crossings(tri, this->VT[u]);
      }
      if (!(crossingsAfter < crossingsBefore))
      {
        return false;
      }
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

  /// Flips edge ab (its triangles (a, b, c) and (b, a, d) become (c, a, d)
  /// and (d, b, c)) if that leaves fewer crossings and no new edge twice.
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
  result.keptVertices = DropUnusedVertices(surface);
  for (int v : result.keptVertices)
  {
    result.repaired.push_back(repairer.RepairedVertices()[v]);
  }
  return result;
}

} // namespace odt
