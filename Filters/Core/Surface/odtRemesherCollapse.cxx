// SPDX-License-Identifier: BSD-3-Clause
// The remesher's collapses of short edges and thin triangles (odtRemesher.h).
#include "odtRemesher.h"

#include "odtGeometry.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace odt
{
namespace remesher
{

int Remesher::CollapseEdges(bool improveAngles)
{
  WorkMesh& w = this->Mesh;
  CollapseState state{ w.VertexTriangles(), std::vector<char>(w.X.size(), 0), std::vector<char>(w.Tris.size(), 0) };
  int collapses = 0;
  for (const CollapseCandidate& cand : this->CollapseCandidates(improveAngles))
  {
    if (state.touched[cand.a] || state.touched[cand.b])
    {
      continue;
    }
    const EdgeKey k = EdgeKeyOf(cand.a, cand.b);
    const bool featureEdge = w.Feature.count(k) > 0;
    int u = -1, v = -1;
    if (!this->ChooseCollapse(cand, k, featureEdge, u, v))
    {
      continue;
    }
    const std::vector<int> nu = state.Neighbours(w, u), nv = state.Neighbours(w, v);
    if (!this->CollapseAllowed(state, u, v, nu, nv, improveAngles))
    {
      continue;
    }
    this->ApplyCollapse(state, u, v, k, featureEdge, nu, nv);
    ++collapses;
  }
  this->RemoveDeadTriangles(state.dead);
  return collapses;
}

std::vector<Remesher::CollapseCandidate> Remesher::CollapseCandidates(bool improveAngles) const
{
  const WorkMesh& w = this->Mesh;
  std::vector<CollapseCandidate> candidates;
  std::unordered_map<EdgeKey, char> seen;
  for (const Triangle& t : w.Tris)
  {
    for (int i = 0; i < 3; ++i)
    {
      const int a = t[i], b = t[(i + 1) % 3];
      if (!seen.emplace(EdgeKeyOf(a, b), 1).second)
      {
        continue;
      }
      const double l = (w.X[a] - w.X[b]).norm();
      if (!improveAngles && l < 0.8 * this->Size(0.5 * (w.X[a] + w.X[b])))
      {
        candidates.push_back({ l, std::min(a, b), std::max(a, b) });
      }
    }
    if (improveAngles && MinAngle(w.X[t[0]], w.X[t[1]], w.X[t[2]]) < 34.0 * Degree)
    {
      int shortest = 0;
      for (int i = 1; i < 3; ++i)
      {
        if ((w.X[t[i]] - w.X[t[(i + 1) % 3]]).squaredNorm() <
          (w.X[t[shortest]] - w.X[t[(shortest + 1) % 3]]).squaredNorm())
        {
          shortest = i;
        }
      }
      const int a = t[shortest], b = t[(shortest + 1) % 3];
      candidates.push_back({ (w.X[a] - w.X[b]).norm(), std::min(a, b), std::max(a, b) });
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const CollapseCandidate& x, const CollapseCandidate& y) {
    return x.length < y.length || (x.length == y.length && (x.a < y.a || (x.a == y.a && x.b < y.b)));
  });
  return candidates;
}

std::vector<int> Remesher::CollapseState::Neighbours(const WorkMesh& w, int v) const
{
  std::vector<int> n;
  for (int t : this->vt[v])
  {
    if (!this->dead[t])
    {
      for (int u : w.Tris[t])
      {
        if (u != v)
        {
          n.push_back(u);
        }
      }
    }
  }
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

bool Remesher::ChooseCollapse(const CollapseCandidate& cand, EdgeKey k, bool featureEdge, int& u, int& v) const
{
  const WorkMesh& w = this->Mesh;
  auto removable = [&](int x) {
    return w.Kind[x] == SurfaceVertexKind::Face || (w.Kind[x] == SurfaceVertexKind::Feature && featureEdge);
  };
  const bool ra = removable(cand.a), rb = removable(cand.b);
  if (ra && (!rb || w.Kind[cand.a] == SurfaceVertexKind::Face || w.Kind[cand.b] != SurfaceVertexKind::Face))
  {
    u = cand.a;
    v = cand.b;
  }
  else if (rb)
  {
    u = cand.b;
    v = cand.a;
  }
  if (u < 0)
  {
    return false;
  }
  // A face vertex never merges into one of a feature edge other than the
  // collapsed one's ends; a feature vertex only slides along its curve.
  return !(w.Kind[u] == SurfaceVertexKind::Feature && w.Feature.at(k) != w.Owner[u]);
}

bool Remesher::CollapseAllowed(const CollapseState& state, int u, int v, const std::vector<int>& nu,
  const std::vector<int>& nv, bool improveAngles) const
{
  std::vector<int> common;
  std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
  if (common.size() != 2)
  {
    return false; // link condition: the collapse would pinch the surface
  }
  const double longest = improveAngles ? 1.6 : 4.0 / 3.0;
  if (!CommonNeighboursKeepValence(state, common) || !this->CollapseKeepsEdgesShort(v, nu, longest))
  {
    return false;
  }
  double newAngle = Pi;
  if (!this->CollapseKeepsFacing(state, u, v, this->StarNormal(state, u, v), newAngle))
  {
    return false;
  }
  return !improveAngles || newAngle > this->SmallestAngleAround(state, u, v);
}

bool Remesher::CommonNeighboursKeepValence(const CollapseState& state, const std::vector<int>& common)
{
  for (int c : common)
  {
    int valence = 0;
    for (int t : state.vt[c])
    {
      valence += !state.dead[t];
    }
    if (valence <= 3)
    {
      return false;
    }
  }
  return true;
}

bool Remesher::CollapseKeepsEdgesShort(int v, const std::vector<int>& nu, double longest) const
{
  const WorkMesh& w = this->Mesh;
  for (int x : nu)
  {
    if (x != v && (w.X[x] - w.X[v]).norm() > longest * this->Size(0.5 * (w.X[x] + w.X[v])))
    {
      return false;
    }
  }
  return true;
}

Vec3 Remesher::StarNormal(const CollapseState& state, int u, int v) const
{
  const WorkMesh& w = this->Mesh;
  // The normal of the two stars together: the surface at the scale of the
  // edge length, smoother than single triangles where the input is
  // crumpled below that scale.
  Vec3 star = Vec3::Zero();
  for (int x : { u, v })
  {
    for (int t : state.vt[x])
    {
      if (!state.dead[t])
      {
        star += AreaVector(w.X[w.Tris[t][0]], w.X[w.Tris[t][1]], w.X[w.Tris[t][2]]);
      }
    }
  }
  return star;
}

bool Remesher::CollapseKeepsFacing(
  const CollapseState& state, int u, int v, const Vec3& star, double& newAngle) const
{
  const WorkMesh& w = this->Mesh;
  for (int t : state.vt[u])
  {
    if (state.dead[t])
    {
      continue;
    }
    const Triangle& tri = w.Tris[t];
    if (std::find(tri.begin(), tri.end(), v) != tri.end())
    {
      continue;
    }
    Vec3 p[3];
    for (int i = 0; i < 3; ++i)
    {
      p[i] = tri[i] == u ? w.X[v] : w.X[tri[i]];
    }
    const Vec3 before = AreaVector(w.X[tri[0]], w.X[tri[1]], w.X[tri[2]]);
    const Vec3 after = AreaVector(p[0], p[1], p[2]);
    // A triangle may turn by up to 30°, or by more when it ends up facing
    // the stars' normal more closely than before (and within 60° of
    // it): that straightens a crease or crevice finer than the edge
    // length instead of keeping its walls, and still never folds.
    const double towards = CosAngle(after, star);
    const bool ok = CosAngle(before, after) > std::cos(30.0 * Degree) ||
      (towards >= SheetCosine && towards > CosAngle(before, star));
    newAngle = std::min(newAngle, MinAngle(p[0], p[1], p[2]));
    if (!ok)
    {
      return false;
    }
  }
  return true;
}

double Remesher::SmallestAngleAround(const CollapseState& state, int u, int v) const
{
  const WorkMesh& w = this->Mesh;
  double smallest = Pi;
  for (int x : { u, v })
  {
    for (int t : state.vt[x])
    {
      if (!state.dead[t])
      {
        smallest = std::min(smallest, MinAngle(w.X[w.Tris[t][0]], w.X[w.Tris[t][1]], w.X[w.Tris[t][2]]));
      }
    }
  }
  return smallest;
}

void Remesher::ApplyCollapse(CollapseState& state, int u, int v, EdgeKey k, bool featureEdge,
  const std::vector<int>& nu, const std::vector<int>& nv)
{
  WorkMesh& w = this->Mesh;
  for (int t : state.vt[u])
  {
    if (state.dead[t])
    {
      continue;
    }
    Triangle& tri = w.Tris[t];
    if (std::find(tri.begin(), tri.end(), v) != tri.end())
    {
      state.dead[t] = 1;
      continue;
    }
    for (int& x : tri)
    {
      x = x == u ? v : x;
    }
  }
  if (featureEdge)
  {
    const int curve = w.Feature.at(k);
    w.Feature.erase(k);
    for (int x : nu)
    {
      auto f = w.Feature.find(EdgeKeyOf(u, x));
      if (f != w.Feature.end())
      {
        w.Feature.erase(f);
        w.Feature[EdgeKeyOf(v, x)] = curve;
      }
    }
  }
  w.Alive[u] = 0;
  state.touched[u] = state.touched[v] = 1;
  for (int x : nu)
  {
    state.touched[x] = 1;
  }
  for (int x : nv)
  {
    state.touched[x] = 1;
  }
}

void Remesher::RemoveDeadTriangles(const std::vector<char>& dead)
{
  WorkMesh& w = this->Mesh;
  std::vector<Triangle> tris;
  std::vector<int> patches;
  for (std::size_t t = 0; t < w.Tris.size(); ++t)
  {
    if (!dead[t])
    {
      tris.push_back(w.Tris[t]);
      patches.push_back(w.TriPatch[t]);
    }
  }
  w.Tris.swap(tris);
  w.TriPatch.swap(patches);
}

} // namespace remesher
} // namespace odt
