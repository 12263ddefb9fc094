// SPDX-License-Identifier: BSD-3-Clause
#include "odtReferenceSurface.h"

#include "odtConstants.h"
#include "odtGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace odt
{

namespace
{
constexpr double Degree = Pi / 180.0;

/// Removes the feature edge ab from the per-vertex neighbour lists.
void RemoveFeatureEdge(std::vector<std::vector<int>>& graph, int a, int b)
{
  auto& na = graph[a];
  na.erase(std::find(na.begin(), na.end(), b));
  auto& nb = graph[b];
  nb.erase(std::find(nb.begin(), nb.end(), a));
}

} // namespace

ReferenceSurface::ReferenceSurface(
  const SurfaceMesh& surface, double featureAngle, double edgeLength, NoiseTreatment noise)
  : Points(surface.points)
  , Triangles(surface.triangles)
{
  this->FindFeatures(featureAngle, edgeLength, noise);
  this->Normals.reserve(this->Triangles.size());
  for (const Triangle& t : this->Triangles)
  {
    const Vec3 n = AreaVector(this->Points[t[0]], this->Points[t[1]], this->Points[t[2]]);
    // A degenerate triangle faces nowhere: it never passes a facing test.
    this->Normals.push_back(n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero());
  }
  this->BuildGrid();
}

Vec3 ReferenceSurface::ProjectToPatch(const Vec3& p, int patch, Vec3* normal) const
{
  return this->ClosestOnPatch(p, patch, nullptr, 0.0, normal);
}

Vec3 ReferenceSurface::ProjectToPatchFacing(
  const Vec3& p, int patch, const Vec3& facing, double minCos, Vec3* normal) const
{
  const double length = facing.norm();
  if (!(length > 0.0))
  {
    return this->ClosestOnPatch(p, patch, nullptr, 0.0, normal);
  }
  const Vec3 unit = facing / length;
  int found = -1;
  const Vec3 q = this->ClosestOnPatch(p, patch, &unit, minCos, normal, &found);
  // No triangle of the patch faces that way (a tiny closed patch): the
  // plain closest point is all there is.
  return found >= 0 ? q : this->ClosestOnPatch(p, patch, nullptr, 0.0, normal);
}

Vec3 ReferenceSurface::ClosestOnPatch(
  const Vec3& p, int patch, const Vec3* facing, double minCos, Vec3* normal, int* triangle) const
{
  int bestTriangle = -1;
  double best = std::numeric_limits<double>::infinity();
  Vec3 bestPoint = p;
  this->Grid.ForEachOutwards(p, best, [&](int t) {
    if (this->Patch[t] != patch || (facing && !(this->Normals[t].dot(*facing) >= minCos)))
    {
      return;
    }
    const Triangle& tri = this->Triangles[t];
    const Vec3 q = ClosestPointOnTriangle(p, this->Points[tri[0]], this->Points[tri[1]], this->Points[tri[2]]);
    const double d = (q - p).squaredNorm();
    if (d < best)
    {
      best = d;
      bestPoint = q;
      bestTriangle = t;
    }
  });
  if (normal && bestTriangle >= 0)
  {
    *normal = this->Normals[bestTriangle];
  }
  if (triangle)
  {
    *triangle = bestTriangle;
  }
  return bestPoint;
}

Vec3 ReferenceSurface::ProjectToCurve(const Vec3& p, int curve) const
{
  double best = std::numeric_limits<double>::infinity();
  Vec3 bestPoint = p;
  for (int s : this->CurveSegments[curve])
  {
    const Vec3 q = ClosestPointOnSegment(p, this->Points[this->Segments[s][0]], this->Points[this->Segments[s][1]]);
    const double d = (q - p).squaredNorm();
    if (d < best)
    {
      best = d;
      bestPoint = q;
    }
  }
  return bestPoint;
}

void ReferenceSurface::FindFeatures(double featureAngle, double edgeLength, NoiseTreatment noise)
{
  EdgeTriangleMap edgeTriangles = this->EdgeTriangles();
  const double cosFeature = std::cos(featureAngle * Degree);
  FeatureGraph graph(this->Points.size());
  std::vector<EdgeKey> featureEdges;
  this->FindFeatureEdges(edgeTriangles, cosFeature, graph, featureEdges);
  const double shortestFeature = ShortestFeatureNetwork * edgeLength;
  this->DropFeatureNoise(shortestFeature, graph, featureEdges);
  if (noise >= NoiseTreatment::FillCrowdedSpots && edgeLength > 0.0)
  {
    this->FilledSpots = this->FillCrowdedSpots(graph, edgeTriangles, edgeLength); // odtCrowdedSpots.cxx
    if (this->FilledSpots > 0)
    {
      // The surface changed: its features again, those of the fans' surface.
      edgeTriangles = this->EdgeTriangles();
      graph.assign(this->Points.size(), {});
      featureEdges.clear();
      this->FindFeatureEdges(edgeTriangles, cosFeature, graph, featureEdges);
      this->DropFeatureNoise(shortestFeature, graph, featureEdges);
    }
  }
  const bool mergeSmallPatches = noise >= NoiseTreatment::MergeSmallPatches;
  // Merging a patch can leave a chain open or a network short, and its
  // merged neighbour still small: hence the loop (each pass removes edges,
  // so it ends).
  const double smallestPatch = SmallestPatchFraction * edgeLength * edgeLength;
  while (mergeSmallPatches)
  {
    const int dropped = this->DropSmallPatches(smallestPatch, LongestNoiseChain * edgeLength, edgeTriangles, graph);
    if (dropped == 0)
    {
      break;
    }
    this->MergedPatchEdges += dropped;
    this->DropFeatureNoise(shortestFeature, graph, featureEdges);
  }
  std::sort(featureEdges.begin(), featureEdges.end()); // deterministic curve numbering
  this->ClassifyVertices(graph, cosFeature);
  this->TraceCurves(graph, featureEdges);
  this->FloodPatches(edgeTriangles);
}

ReferenceSurface::EdgeTriangleMap ReferenceSurface::EdgeTriangles() const
{
  const int nt = static_cast<int>(this->Triangles.size());
  EdgeTriangleMap edgeTriangles;
  edgeTriangles.reserve(3 * nt);
  for (int t = 0; t < nt; ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      auto [it, inserted] = edgeTriangles.try_emplace(
        EdgeKeyOf(this->Triangles[t][i], this->Triangles[t][(i + 1) % 3]), std::array<int, 2>{ t, -1 });
      if (!inserted)
      {
        it->second[1] = t;
      }
    }
  }
  return edgeTriangles;
}

void ReferenceSurface::FindFeatureEdges(
  const EdgeTriangleMap& edgeTriangles, double cosFeature, FeatureGraph& graph, std::vector<EdgeKey>& edges) const
{
  const int nt = static_cast<int>(this->Triangles.size());
  std::vector<Vec3> normals(nt);
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = this->Triangles[t];
    normals[t] = AreaVector(this->Points[tri[0]], this->Points[tri[1]], this->Points[tri[2]]);
  }
  for (const auto& [key, tris] : edgeTriangles)
  {
    // A fill's edges are never features: the fan is a stand-in for noise.
    const bool filled = !this->Filled.empty() && (this->Filled[tris[0]] || (tris[1] >= 0 && this->Filled[tris[1]]));
    if (tris[1] >= 0 && !filled && CosAngle(normals[tris[0]], normals[tris[1]]) < cosFeature)
    {
      const int a = EdgeKeyFirst(key), b = EdgeKeySecond(key);
      edges.push_back(key);
      graph[a].push_back(b);
      graph[b].push_back(a);
    }
  }
}

// Noise, not features: chains that end without meeting another feature
// (pruned from their free end; a CAD part's sharp edges form closed
// networks) and networks shorter in all than `shortestFeature` (a scan's
// spikes and pits). Both are what a 60° test finds on scanned or organic
// surfaces, whose corners would otherwise pin tiny triangles.
void ReferenceSurface::DropFeatureNoise(double shortestFeature, FeatureGraph& graph, std::vector<EdgeKey>& edges) const
{
  PruneOpenChains(graph);
  this->DropShortNetworks(shortestFeature, graph);
  edges.erase(std::remove_if(edges.begin(), edges.end(),
                [&](EdgeKey k) {
                  const auto& na = graph[EdgeKeyFirst(k)];
                  return std::find(na.begin(), na.end(), EdgeKeySecond(k)) == na.end();
                }),
    edges.end());
}

void ReferenceSurface::PruneOpenChains(FeatureGraph& graph)
{
  const int np = static_cast<int>(graph.size());
  std::vector<int> ends;
  for (int v = 0; v < np; ++v)
  {
    if (graph[v].size() == 1)
    {
      ends.push_back(v);
    }
  }
  while (!ends.empty())
  {
    const int v = ends.back();
    ends.pop_back();
    if (graph[v].size() != 1)
    {
      continue;
    }
    const int u = graph[v][0];
    RemoveFeatureEdge(graph, v, u);
    if (graph[u].size() == 1)
    {
      ends.push_back(u);
    }
  }
}

void ReferenceSurface::DropShortNetworks(double shortestFeature, FeatureGraph& graph) const
{
  const int np = static_cast<int>(graph.size());
  std::vector<int> component(np, -1);
  std::vector<double> length;
  for (int seed = 0; seed < np; ++seed)
  {
    if (graph[seed].empty() || component[seed] >= 0)
    {
      continue;
    }
    const int c = static_cast<int>(length.size());
    length.push_back(0.0);
    std::vector<int> stack{ seed };
    component[seed] = c;
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for (int u : graph[v])
      {
        length[c] += 0.5 * (this->Points[u] - this->Points[v]).norm(); // each edge seen twice
        if (component[u] < 0)
        {
          component[u] = c;
          stack.push_back(u);
        }
      }
    }
  }
  for (int v = 0; v < np; ++v)
  {
    if (component[v] >= 0 && length[component[v]] < shortestFeature)
    {
      graph[v].clear();
    }
  }
}

int ReferenceSurface::DropSmallPatches(
  double smallestPatch, double longChain, const EdgeTriangleMap& edgeTriangles, FeatureGraph& graph) const
{
  std::vector<int> patch;
  const int patches = FloodTriangles(this->Triangles, edgeTriangles,
    [&](int a, int b) { return std::find(graph[a].begin(), graph[a].end(), b) != graph[a].end(); }, patch);
  std::vector<double> area(patches, 0.0);
  for (std::size_t t = 0; t < this->Triangles.size(); ++t)
  {
    const Triangle& tri = this->Triangles[t];
    area[patch[t]] += 0.5 * AreaVector(this->Points[tri[0]], this->Points[tri[1]], this->Points[tri[2]]).norm();
  }
  // Every edge of a small patch's ring is dropped, so the patch joins all its
  // neighbours; the chains this leaves open are pruned by the caller. (Merging
  // it into one neighbour only, across the longest shared border, keeps a
  // curve that runs along it whole, but it leaves the scan's crumpled ridges
  // in place: on the femur at 1000 points, 10 tets below 15° instead of 2.)
  const int np = static_cast<int>(graph.size());
  // (an open edge's second triangle is −1: no patch there)
  auto smallPatch = [&](int t) { return t >= 0 && area[patch[t]] < smallestPatch; };
  auto small = [&](int a, int b) {
    const auto& tris = edgeTriangles.at(EdgeKeyOf(a, b));
    return smallPatch(tris[0]) || smallPatch(tris[1]);
  };
  // A small patch that ends a long feature is no noise: a 1e6 × 1 × 1 box's
  // end caps are 1e-12 of L² and more, and their merge left the four long
  // edges open, so the pruning removed every feature of the box (and its
  // remesh, a smooth tube, failed its check after 20 s). Such a patch is
  // kept when a chain that the merge would leave open runs on, to its next
  // branch, for more than LongestNoiseChain·L (`longChain`).
  std::vector<char> keep(patches, 0);
  for (int a = 0; a < np; ++a)
  {
    int outgoing = 0, next = -1;
    bool onSmallRing = false;
    for (int b : graph[a])
    {
      if (small(a, b))
        onSmallRing = true;
      else
        ++outgoing, next = b;
    }
    if (!onSmallRing || outgoing != 1)
    {
      continue; // no chain end made here
    }
    double length = 0.0;
    for (int previous = a, v = next;;)
    {
      length += (this->Points[v] - this->Points[previous]).norm();
      if (length > longChain || graph[v].size() != 2 || v == a)
      {
        break;
      }
      const int after = graph[v][0] == previous ? graph[v][1] : graph[v][0];
      previous = v;
      v = after;
    }
    if (length > longChain)
    {
      for (int b : graph[a])
      {
        if (small(a, b))
        {
          for (int t : edgeTriangles.at(EdgeKeyOf(a, b)))
          {
            if (smallPatch(t))
            {
              keep[patch[t]] = 1;
            }
          }
        }
      }
    }
  }
  auto noise = [&](int t) { return smallPatch(t) && !keep[patch[t]]; };
  std::vector<std::array<int, 2>> drop;
  for (int a = 0; a < np; ++a)
  {
    for (int b : graph[a])
    {
      const auto& tris = edgeTriangles.at(EdgeKeyOf(a, b));
      if (a < b && (noise(tris[0]) || noise(tris[1])))
      {
        drop.push_back({ a, b });
      }
    }
  }
  for (const auto& [a, b] : drop)
  {
    RemoveFeatureEdge(graph, a, b);
  }
  return static_cast<int>(drop.size());
}

void ReferenceSurface::ClassifyVertices(const FeatureGraph& graph, double cosFeature)
{
  const int np = static_cast<int>(this->Points.size());
  this->Kind.assign(np, SurfaceVertexKind::Face);
  this->Owner.assign(np, -1);
  for (int v = 0; v < np; ++v)
  {
    if (!graph[v].empty())
    {
      this->Kind[v] = this->IsCorner(graph, v, cosFeature) ? SurfaceVertexKind::Corner : SurfaceVertexKind::Feature;
    }
  }
}

bool ReferenceSurface::IsCorner(const FeatureGraph& graph, int v, double cosTurn) const
{
  const auto& nb = graph[v];
  return nb.size() != 2 ||
    CosAngle(this->Points[v] - this->Points[nb[0]], this->Points[nb[1]] - this->Points[v]) < cosTurn;
}

void ReferenceSurface::TraceCurves(const FeatureGraph& graph, const std::vector<EdgeKey>& edges)
{
  std::unordered_map<EdgeKey, bool> used;
  auto walk = [&](int start, int next) {
    const int curve = static_cast<int>(this->CurveSegments.size());
    this->CurveSegments.emplace_back();
    int prev = start, cur = next;
    while (true)
    {
      const EdgeKey k = EdgeKeyOf(prev, cur);
      if (used[k])
      {
        break;
      }
      used[k] = true;
      this->FeatureCurve[k] = curve;
      this->CurveSegments[curve].push_back(static_cast<int>(this->Segments.size()));
      this->Segments.push_back({ prev, cur });
      if (this->Kind[cur] != SurfaceVertexKind::Feature)
      {
        break;
      }
      this->Owner[cur] = curve;
      const auto& nb = graph[cur];
      const int after = nb[0] == prev ? nb[1] : nb[0];
      prev = cur;
      cur = after;
    }
  };
  for (EdgeKey k : edges)
  {
    if (used[k])
    {
      continue;
    }
    const int a = EdgeKeyFirst(k), b = EdgeKeySecond(k);
    if (this->Kind[a] == SurfaceVertexKind::Corner)
    {
      walk(a, b);
    }
    else if (this->Kind[b] == SurfaceVertexKind::Corner)
    {
      walk(b, a);
    }
  }
  // What is left are closed loops without a corner: the first vertex of
  // each becomes one, so that every curve has an anchor.
  for (EdgeKey k : edges)
  {
    if (!used[k])
    {
      const int a = EdgeKeyFirst(k), b = EdgeKeySecond(k);
      this->Kind[a] = SurfaceVertexKind::Corner;
      this->Owner[a] = -1;
      walk(a, b);
    }
  }
}

void ReferenceSurface::FloodPatches(const EdgeTriangleMap& edgeTriangles)
{
  const int nt = static_cast<int>(this->Triangles.size());
  this->Patches = FloodTriangles(this->Triangles, edgeTriangles,
    [&](int a, int b) { return this->FeatureCurve.count(EdgeKeyOf(a, b)) > 0; }, this->Patch);
  for (int t = 0; t < nt; ++t)
  {
    for (int v : this->Triangles[t])
    {
      if (this->Kind[v] == SurfaceVertexKind::Face)
      {
        this->Owner[v] = this->Patch[t];
      }
    }
  }
}

void ReferenceSurface::BuildGrid()
{
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double edgeSum = 0.0;
  for (const Triangle& t : this->Triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      lo = lo.cwiseMin(this->Points[t[i]]);
      hi = hi.cwiseMax(this->Points[t[i]]);
      edgeSum += (this->Points[t[i]] - this->Points[t[(i + 1) % 3]]).norm();
    }
  }
  const double meanEdge = edgeSum / std::max<std::size_t>(1, 3 * this->Triangles.size());
  const double extent = (hi - lo).maxCoeff();
  const double cellSize = std::max({ meanEdge, extent / 96.0, 1e-12 });
  std::array<int, 3> dims;
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / cellSize)));
  }
  this->Grid = TriangleGrid(this->Points, this->Triangles, lo, cellSize, dims);
}

} // namespace odt
