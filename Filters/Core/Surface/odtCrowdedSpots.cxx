// SPDX-License-Identifier: BSD-3-Clause
// The fill of crowded spots of the reference surface (odtReferenceSurface.h,
// NoiseTreatment::FillCrowdedSpots): a scan's noise below the mesh size, cut
// out and replaced by a fan over each rim loop of the hole.
#include "odtReferenceSurface.h"

#include "odtConstants.h"
#include "odtGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace odt
{

namespace
{
/// A feature vertex whose two feature edges turn by more than this is a
/// corner for the crowding count (cos 60°).
constexpr double CornerTurnCosine = 0.5;

/// Points bucketed in cubic cells of side `cell`, for the queries within
/// that distance.
class PointBuckets
{
public:
  explicit PointBuckets(double cell)
    : Cell(cell)
  {
  }

  void Add(const Vec3& p, int id) { this->Cells[this->Key(p, 0, 0, 0)].push_back(id); }

  /// Calls f(id) for every point added in the 27 cells around p: all of
  /// those within `cell` of p, and some farther.
  template <typename F>
  void ForEachNear(const Vec3& p, F&& f) const
  {
    for (int i = -1; i <= 1; ++i)
    {
      for (int j = -1; j <= 1; ++j)
      {
        for (int k = -1; k <= 1; ++k)
        {
          const auto it = this->Cells.find(this->Key(p, i, j, k));
          if (it != this->Cells.end())
          {
            for (int id : it->second)
            {
              f(id);
            }
          }
        }
      }
    }
  }

private:
  double Cell;
  std::unordered_map<std::uint64_t, std::vector<int>> Cells;

  std::uint64_t Key(const Vec3& p, int di, int dj, int dk) const
  {
    // 21 bits per axis, wrapped: distant cells may share a key, which only
    // adds candidates.
    auto axis = [&](int k, int d) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(p[k] / this->Cell)) + d) & 0x1FFFFF;
    };
    return (axis(0, di) << 42) | (axis(1, dj) << 21) | axis(2, dk);
  }
};

/// The other triangle of the edge ab of triangle t (−1 on an open edge).
template <class EdgeTriangleMap>
int Across(const EdgeTriangleMap& edgeTriangles, int t, int a, int b)
{
  const auto& tris = edgeTriangles.at(EdgeKeyOf(a, b));
  return tris[0] == t ? tris[1] : tris[0];
}
} // namespace

std::vector<char> ReferenceSurface::CrowdedSpot(
  const FeatureGraph& graph, const EdgeTriangleMap& edgeTriangles, double edgeLength) const
{
  const int np = static_cast<int>(graph.size());
  const int nt = static_cast<int>(this->Triangles.size());
  std::vector<Vec3> middles; // of the feature edges
  std::vector<double> lengths;
  PointBuckets edges(edgeLength), corners(edgeLength);
  for (int a = 0; a < np; ++a)
  {
    for (int b : graph[a])
    {
      if (a < b)
      {
        edges.Add(0.5 * (this->Points[a] + this->Points[b]), static_cast<int>(middles.size()));
        middles.push_back(0.5 * (this->Points[a] + this->Points[b]));
        lengths.push_back((this->Points[a] - this->Points[b]).norm());
      }
    }
    // (DropFeatureNoise left no chain end: the corners are branch points and turns.)
    if (!graph[a].empty() && this->IsCorner(graph, a, CornerTurnCosine))
    {
      corners.Add(this->Points[a], a);
    }
  }
  const double reach = CrowdedSpotReach * edgeLength;
  PointBuckets crowded(reach);
  bool any = false;
  for (int v = 0; v < np; ++v)
  {
    if (graph[v].empty())
    {
      continue;
    }
    const Vec3& x = this->Points[v];
    double length = 0.0;
    edges.ForEachNear(x, [&](int e) { length += (middles[e] - x).norm() < edgeLength ? lengths[e] : 0.0; });
    int cornersNear = 0;
    corners.ForEachNear(x, [&](int c) { cornersNear += (this->Points[c] - x).norm() < edgeLength; });
    if (length > CrowdedFeatureLength * edgeLength && cornersNear >= CrowdedCorners)
    {
      crowded.Add(x, v);
      any = true;
    }
  }
  std::vector<char> spot(nt, 0);
  if (!any)
  {
    return spot;
  }
  std::vector<char> near(np, 0);
  for (int v = 0; v < np; ++v)
  {
    crowded.ForEachNear(this->Points[v], [&](int c) { near[v] = near[v] || (this->Points[c] - this->Points[v]).norm() < reach; });
  }
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = this->Triangles[t];
    spot[t] = near[tri[0]] || near[tri[1]] || near[tri[2]];
  }
  for (bool grown = true; grown;)
  {
    grown = false;
    for (int t = 0; t < nt; ++t)
    {
      const Triangle& tri = this->Triangles[t];
      int around = 0;
      for (int i = 0; i < 3 && !spot[t]; ++i)
      {
        const int other = Across(edgeTriangles, t, tri[i], tri[(i + 1) % 3]);
        around += other >= 0 && spot[other];
      }
      if (!spot[t] && around >= 2)
      {
        spot[t] = 1;
        grown = true;
      }
    }
  }
  // Each body keeps its largest piece outside the spot. A smaller piece the
  // spot cuts off would close into a bubble of its own with its fan (the
  // femur at 700 points): it joins the spot when it is small, and the fill
  // is not made when it is not (a spot around a band of a part). A body
  // wholly in the spot (a small noisy body) has no rim: it stays as it is.
  std::vector<int> body, piece; // piece: the components split at the spot's rim
  const int bodies = FloodTriangles(this->Triangles, edgeTriangles, [](int, int) { return false; }, body);
  const int pieces = FloodTriangles(this->Triangles, edgeTriangles,
    [&](int a, int b) {
      const auto& tris = edgeTriangles.at(EdgeKeyOf(a, b));
      return tris[1] >= 0 && spot[tris[0]] != spot[tris[1]];
    },
    piece);
  std::vector<double> area(pieces, 0.0);
  for (int t = 0; t < nt; ++t)
  {
    if (!spot[t])
    {
      const Triangle& tri = this->Triangles[t];
      area[piece[t]] += 0.5 * AreaVector(this->Points[tri[0]], this->Points[tri[1]], this->Points[tri[2]]).norm();
    }
  }
  std::vector<int> largest(bodies, -1);
  for (int t = 0; t < nt; ++t)
  {
    const int p = piece[t], b = body[t];
    if (!spot[t] && (largest[b] < 0 || area[p] > area[largest[b]]))
    {
      largest[b] = p;
    }
  }
  const double smallPiece = Pi * std::pow(2.0 * CrowdedSpotReach * edgeLength, 2);
  for (int t = 0; t < nt; ++t)
  {
    const int p = piece[t], b = body[t];
    if (!spot[t] && p != largest[b])
    {
      if (area[p] > smallPiece)
      {
        return std::vector<char>(nt, 0);
      }
      spot[t] = 1;
    }
    spot[t] = spot[t] && largest[b] >= 0;
  }
  return spot;
}

int ReferenceSurface::FillCrowdedSpots(
  const FeatureGraph& graph, const EdgeTriangleMap& edgeTriangles, double edgeLength)
{
  const std::vector<char> spot = this->CrowdedSpot(graph, edgeTriangles, edgeLength);
  const int nt = static_cast<int>(this->Triangles.size());
  // The rim: the spot's edges whose other triangle stays, each in its spot
  // triangle's direction, so that the fan keeps the surface's orientation.
  std::unordered_map<int, int> next;
  for (int t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3 && spot[t]; ++i)
    {
      const int a = this->Triangles[t][i], b = this->Triangles[t][(i + 1) % 3];
      const int other = Across(edgeTriangles, t, a, b);
      if (other < 0 || (!spot[other] && !next.emplace(a, b).second))
      {
        return 0; // an open edge, or a rim through a vertex twice
      }
    }
  }
  if (next.empty())
  {
    return 0; // no spot, or a whole component
  }
  std::vector<int> starts;
  for (const auto& [a, b] : next)
  {
    starts.push_back(a);
  }
  std::sort(starts.begin(), starts.end()); // the same fans whatever the map's order
  std::vector<std::vector<int>> loops;
  std::unordered_map<int, bool> walked;
  for (int start : starts)
  {
    if (walked[start])
    {
      continue;
    }
    std::vector<int> loop;
    for (int v = start; !walked[v]; v = next.at(v))
    {
      walked[v] = true;
      loop.push_back(v);
      if (next.find(next.at(v)) == next.end())
      {
        return 0; // the rim does not close
      }
    }
    if (next.at(loop.back()) != start || loop.size() < 3)
    {
      return 0;
    }
    loops.push_back(std::move(loop));
  }
  std::vector<Triangle> kept;
  for (int t = 0; t < nt; ++t)
  {
    if (!spot[t])
    {
      kept.push_back(this->Triangles[t]);
    }
  }
  const std::size_t firstFan = kept.size();
  for (const std::vector<int>& loop : loops)
  {
    Vec3 centroid = Vec3::Zero();
    for (int v : loop)
    {
      centroid += this->Points[v];
    }
    const int c = static_cast<int>(this->Points.size());
    this->Points.push_back(centroid / static_cast<double>(loop.size()));
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      kept.push_back({ loop[i], loop[(i + 1) % loop.size()], c });
    }
  }
  // The spot's own vertices stay in Points, in no triangle: the remesher
  // never makes them alive.
  this->Filled.assign(kept.size(), 0);
  std::fill(this->Filled.begin() + static_cast<std::ptrdiff_t>(firstFan), this->Filled.end(), 1);
  this->Triangles.swap(kept);
  return static_cast<int>(loops.size());
}

} // namespace odt
