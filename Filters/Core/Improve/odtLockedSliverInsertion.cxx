// SPDX-License-Identifier: BSD-3-Clause
// The locked-sliver insertion of the mesh-improvement stage (odtImproveMesh.h,
// odtImprover.h).
#include "odtImprover.h"

#include "odtGeometry.h"
#include "odtPredicates.h"
#include "odtQuality.h"

#include <algorithm>
#include <array>
#include <set>

namespace odt
{
namespace improver
{

bool Improver::IsLockedSliver(int t) const
{
  const Tetrahedron& T = this->Mesh.GetTet(t);
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  return std::all_of(T.begin(), T.end(), [&](int v) { return this->IsBoundaryVertex(v); }) &&
    ComputeTetQuality(x[T[0]], x[T[1]], x[T[2]], x[T[3]]).minDihedral < this->P.lockedSliverAngle;
}

bool Improver::Contains(const Tetrahedron& T, const Vec3& p) const
{
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  for (int k = 0; k < 4; ++k)
  {
    std::array<const Vec3*, 4> corner = { &x[T[0]], &x[T[1]], &x[T[2]], &x[T[3]] };
    corner[k] = &p;
    if (TetOrientation(*corner[0], *corner[1], *corner[2], *corner[3]) <= 0)
    {
      return false;
    }
  }
  return true;
}

std::vector<Vec3> Improver::BisectorStarts(int t) const
{
  std::vector<Vec3> starts;
  const Tetrahedron T = this->Mesh.GetTet(t);
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  std::vector<int> ring;
  for (const auto& e : TetEdges)
  {
    const int a = T[e[0]], b = T[e[1]];
    if (this->Mesh.GetEdgeRing(t, a, b, ring))
    {
      continue; // a closed ring: an interior edge
    }
    std::vector<int> thirds; // the third vertices of the edge's boundary faces
    for (int s : ring)
    {
      const Tetrahedron& S = this->Mesh.GetTet(s);
      for (int k = 0; k < 4; ++k)
      {
        // The face opposite S[k] holds a and b when S[k] is neither; on
        // the boundary, its third vertex is the one left.
        if (S[k] == a || S[k] == b || this->Mesh.GetNeighbour(s, k) != Tetrahedralization::NoTet)
        {
          continue;
        }
        for (int j = 0; j < 4; ++j)
        {
          if (j != k && S[j] != a && S[j] != b)
          {
            thirds.push_back(S[j]);
          }
        }
      }
    }
    std::sort(thirds.begin(), thirds.end());
    thirds.erase(std::unique(thirds.begin(), thirds.end()), thirds.end());
    if (thirds.size() != 2)
    {
      continue;
    }
    const Vec3 axis = (x[b] - x[a]).normalized();
    const Vec3 u0 = (x[thirds[0]] - x[a]) - axis * axis.dot(x[thirds[0]] - x[a]);
    const Vec3 u1 = (x[thirds[1]] - x[a]) - axis * axis.dot(x[thirds[1]] - x[a]);
    const Vec3 sum = u0.normalized() + u1.normalized();
    const Vec3 mid = 0.5 * (x[a] + x[b]);
    const double length = (x[b] - x[a]).norm();
    for (const double sign : { 1.0, -1.0 }) // inward: into a tetrahedron of the fan
    {
      const Vec3 w = sign * sum.normalized();
      if (sum.norm() < 1e-6 ||
        std::none_of(ring.begin(), ring.end(),
          [&](int s) { return this->Contains(this->Mesh.GetTet(s), mid + 1e-3 * length * w); }))
      {
        continue;
      }
      for (const double f : LockedBisectorStarts)
      {
        starts.push_back(mid + f * length * w);
      }
    }
  }
  return starts;
}

void Improver::Restore(const Mark& mark)
{
  while (this->Journal.size() > mark.journal)
  {
    const JournalEntry e = std::move(this->Journal.back());
    this->Journal.pop_back();
    if (e.vertex >= 0)
    {
      this->Mesh.SetPoint(e.vertex, e.from);
      this->Rho[e.vertex] = e.densityFrom;
      for (int s : this->Star(e.vertex))
      {
        this->Quality[s] = this->Measure(this->Mesh.GetPoints(), this->Mesh.GetTet(s));
      }
      continue;
    }
    std::vector<int> filled, again;
    for (const Tetrahedron& c : e.created)
    {
      filled.push_back(this->FindTet(c));
    }
    // The old tetrahedra tiled this cavity: the replacement is valid (the
    // orientations are those of the positions then, which the moves
    // journaled before it restore next).
    this->Mesh.ReplaceCavity(filled, e.removed, &again, false);
    this->Quality.resize(std::max<std::size_t>(this->Quality.size(), this->Mesh.GetTetCapacity()), 1.0);
    for (std::size_t i = 0; i < again.size(); ++i)
    {
      this->Quality[again[i]] = e.quality[i];
    }
  }
  // The vertices the attempt added are isolated now: reuse the first.
  this->SpareVertex = mark.spareVertex >= 0 ? mark.spareVertex
    : this->Mesh.GetNumberOfVertices() > mark.vertices ? mark.vertices
                                                       : -1;
  this->Out = mark.outcome;
}

namespace
{
Tetrahedron Sorted(Tetrahedron t)
{
  std::sort(t.begin(), t.end());
  return t;
}
} // namespace

Improver::Change Improver::ChangeSince(const Mark& mark, const Tetrahedron& t) const
{
  Change c;
  std::set<Tetrahedron> created, original; // made by the attempt; there before it and changed by it
  std::vector<Tetrahedron> reshaped;
  const Tetrahedron sliver = Sorted(t);
  for (std::size_t k = mark.journal; k < this->Journal.size(); ++k)
  {
    const JournalEntry& e = this->Journal[k];
    for (std::size_t i = 0; i < e.removed.size(); ++i)
    {
      const Tetrahedron key = Sorted(e.removed[i]);
      if (!created.count(key) && original.insert(key).second)
      {
        c.oldWorst = std::min(c.oldWorst, e.quality[i]);
        c.touches = c.touches || key == sliver;
        if (e.vertex >= 0)
        {
          reshaped.push_back(key);
        }
      }
    }
    for (const Tetrahedron& n : e.created)
    {
      created.insert(Sorted(n));
    }
  }
  created.insert(reshaped.begin(), reshaped.end());
  for (const Tetrahedron& key : created)
  {
    const int s = this->FindTet(key);
    if (s >= 0)
    {
      c.changed.push_back(s);
      if (this->Quality[s] < c.newWorst)
      {
        c.newWorst = this->Quality[s];
        c.worstTet = s;
      }
    }
  }
  return c;
}

Improver::Change Improver::InsertAndRepair(int t, const Vec3* start, const Mark& mark)
{
  const Tetrahedron sliver = this->Mesh.GetTet(t);
  const std::vector<int> slots = this->Neighbourhood(t, InsertionDepth);
  std::size_t root = 0;
  if (start)
  {
    root = std::find_if(slots.begin(), slots.end(),
             [&](int s) { return this->Contains(this->Mesh.GetTet(s), *start); }) - slots.begin();
  }
  const int newVertex = this->SpareVertex >= 0 ? this->SpareVertex : this->Mesh.GetNumberOfVertices();
  const VertexChange r = root < slots.size()
    ? BestInsertion(this->Mesh.GetPoints(), this->Tuples(slots), static_cast<int>(root), newVertex, this->Measure, start)
    : VertexChange{};
  const std::vector<int> removed = r.found ? this->SlotsOf(r.removed, slots) : std::vector<int>{};
  if (!r.found || removed.size() != r.removed.size())
  {
    return {};
  }
  this->PlaceVertex(newVertex, r.position);
  if (!this->Replace(removed, r.added))
  {
    this->SpareVertex = newVertex; // isolated: kept for the next insertion
    return {};
  }
  ++this->Out.insertions;
  std::vector<int> failed;
  for (int step = 0; step < LockedRepairSteps; ++step)
  {
    int worst = -1;
    for (int s : this->ChangeSince(mark, sliver).changed)
    {
      if (this->Quality[s] < this->Threshold && std::find(failed.begin(), failed.end(), s) == failed.end() &&
        (worst < 0 || this->Quality[s] < this->Quality[worst]))
      {
        worst = s;
      }
    }
    if (worst < 0)
    {
      break;
    }
    if (this->ImproveTet(worst))
    {
      failed.clear();
    }
    else
    {
      failed.push_back(worst);
    }
  }
  return this->ChangeSince(mark, sliver);
}

bool Improver::InsertAtLockedSlivers()
{
  // By their vertices: an undone attempt puts tetrahedra back into other slots.
  // Worst first, and only the LockedSliverLimit worst: where there are more,
  // the boundary itself is the problem (a kept CAD boundary's thin
  // triangles), which no interior vertex mends, and each costs some
  // hundred operations.
  std::vector<std::pair<double, Tetrahedron>> slivers;
  for (int t = 0; t < this->Mesh.GetTetCapacity(); ++t)
  {
    if (this->Mesh.IsAlive(t) && this->Quality[t] < this->Threshold && this->IsLockedSliver(t))
    {
      slivers.emplace_back(this->Quality[t], this->Mesh.GetTet(t));
    }
  }
  std::sort(slivers.begin(), slivers.end());
  slivers.resize(std::min<std::size_t>(slivers.size(), LockedSliverLimit));
  for (const auto& [quality, sliver] : slivers)
  {
    if (this->Visit && this->Visit->ShouldAbort())
    {
      return false;
    }
    const int t = this->FindTet(sliver);
    if (t < 0 || !(this->Quality[t] < this->Threshold))
    {
      continue; // gone, or mended, with an earlier one
    }
    this->Journaling = true;
    this->Out.lockedInsertions += this->InsertNear(t, LockedInsertionLevels, LockedInsertionBeam);
    this->Journaling = false;
    this->Journal.clear(); // kept or undone: nothing left to undo
  }
  return true;
}

int Improver::FindTet(const Tetrahedron& tet) const
{
  const Tetrahedron key = Sorted(tet);
  for (int s : this->Star(tet[0]))
  {
    if (Sorted(this->Mesh.GetTet(s)) == key)
    {
      return s;
    }
  }
  return -1;
}

bool Improver::InsertNear(int t, int levels, int beam)
{
  const Mark mark = this->Save();
  const Tetrahedron sliver = this->Mesh.GetTet(t);
  auto restore = [&]() {
    this->Restore(mark);
    t = this->FindTet(sliver);
  };
  const std::vector<Vec3> starts = this->BisectorStarts(t);
  auto insert = [&](int i) { return this->InsertAndRepair(t, i < 0 ? nullptr : &starts[i], mark); };
  auto deeper = [&](const Change& c) {
    this->InsertNear(c.worstTet, levels - 1, 1);
    return this->ChangeSince(mark, sliver);
  };
  auto gain = [](const Change& c) { return c.touches && c.newWorst > c.oldWorst ? c.newWorst : -1.0; };
  std::vector<std::pair<double, int>> ranked; // (−worst made, start); start −1: the centroid
  for (int i = -1; i < static_cast<int>(starts.size()); ++i)
  {
    const Change c = insert(i);
    if (gain(c) >= this->Threshold)
    {
      return true; // as good as it needs to be: kept as it is
    }
    if (c.touches)
    {
      ranked.emplace_back(-c.newWorst, i);
    }
    restore();
  }
  std::sort(ranked.begin(), ranked.end());
  double bestGain = -1.0;
  int best = -2;
  bool bestDeeper = false;
  for (std::size_t k = 0; k < ranked.size() && static_cast<int>(k) < std::max(1, levels > 1 ? beam : 1); ++k)
  {
    const int i = ranked[k].second;
    const Change c = insert(i);
    if (gain(c) > bestGain)
    {
      bestGain = gain(c);
      best = i;
      bestDeeper = false;
    }
    if (levels > 1 && c.worstTet >= 0)
    {
      const double g = gain(deeper(c));
      if (g >= this->Threshold)
      {
        return true;
      }
      if (g > bestGain)
      {
        bestGain = g;
        best = i;
        bestDeeper = true;
      }
    }
    restore();
  }
  if (best == -2)
  {
    return false;
  }
  // Again: the same operations, though in slots the undo renumbered, so
  // ties may fall the other way; kept only if it still gains.
  const Change c = insert(best);
  if (gain(bestDeeper ? deeper(c) : c) < 0.0)
  {
    this->Restore(mark);
    return false;
  }
  return true;
}

} // namespace improver
} // namespace odt
