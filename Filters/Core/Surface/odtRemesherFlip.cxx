// SPDX-License-Identifier: BSD-3-Clause
// The remesher's flips towards the Delaunay triangulation (odtRemesher.h).
#include "odtRemesher.h"

#include "odtGeometry.h"

#include <algorithm>
#include <cmath>

namespace odt
{
namespace remesher
{

int Remesher::FlipToDelaunay()
{
  FlipState state = this->FlipAdjacency();
  int flips = 0;
  for (int pass = 0; pass < 10; ++pass)
  {
    int passFlips = 0;
    // The flips append their new edges to the keys: visited in this pass.
    for (std::size_t e = 0; e < state.keys.size(); ++e)
    {
      passFlips += this->FlipEdge(state, state.keys[e]);
    }
    flips += passFlips;
    if (passFlips == 0)
    {
      break;
    }
  }
  return flips;
}

Remesher::FlipState Remesher::FlipAdjacency() const
{
  const WorkMesh& w = this->Mesh;
  FlipState state;
  std::unordered_map<EdgeKey, std::array<int, 2>>& edges = state.edges;
  std::vector<int>& valence = state.valence;
  valence.assign(w.X.size(), 0);
  for (int t = 0; t < static_cast<int>(w.Tris.size()); ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      ++valence[w.Tris[t][i]];
      auto [it, inserted] =
        edges.try_emplace(EdgeKeyOf(w.Tris[t][i], w.Tris[t][(i + 1) % 3]), std::array<int, 2>{ t, -1 });
      if (!inserted)
      {
        it->second[1] = t;
      }
    }
  }
  std::vector<EdgeKey>& keys = state.keys;
  keys.reserve(edges.size());
  for (const auto& e : edges)
  {
    keys.push_back(e.first);
  }
  std::sort(keys.begin(), keys.end());
  return state;
}

int Remesher::FlipEdge(FlipState& state, EdgeKey k)
{
  const WorkMesh& w = this->Mesh;
  auto it = state.edges.find(k);
  if (it == state.edges.end() || w.Feature.count(k) || it->second[1] < 0)
  {
    return 0;
  }
  const int t0 = it->second[0], t1 = it->second[1];
  int a = -1, b = -1, c = -1, d = -1;
  if (!this->OrientQuad(k, t0, t1, a, b, c, d))
  {
    return 0;
  }
  const Vec3 &xa = w.X[a], &xb = w.X[b], &xc = w.X[c], &xd = w.X[d];
  if (Angle(xa - xc, xb - xc) + Angle(xa - xd, xb - xd) <= Pi + 1e-9)
  {
    return 0; // already locally Delaunay
  }
  if (state.valence[a] <= 3 || state.valence[b] <= 3 || state.edges.count(EdgeKeyOf(c, d)))
  {
    return 0;
  }
  if (!FlipKeepsShape(xa, xb, xc, xd))
  {
    return 0; // the flip would change the shape
  }
  this->ApplyFlip(state, it, t0, t1, a, b, c, d);
  return 1;
}

bool Remesher::OrientQuad(EdgeKey k, int t0, int t1, int& a, int& b, int& c, int& d) const
{
  const WorkMesh& w = this->Mesh;
  // Orient: t0 = (a, b, c), t1 = (b, a, d).
  for (int i = 0; i < 3; ++i)
  {
    const int x = w.Tris[t0][i], y = w.Tris[t0][(i + 1) % 3];
    if (EdgeKeyOf(x, y) == k)
    {
      a = x;
      b = y;
      c = w.Tris[t0][(i + 2) % 3];
    }
  }
  for (int x : w.Tris[t1])
  {
    if (x != a && x != b)
    {
      d = x;
    }
  }
  return !(a < 0 || d < 0 || c == d);
}

bool Remesher::FlipKeepsShape(const Vec3& xa, const Vec3& xb, const Vec3& xc, const Vec3& xd)
{
  const double flat = std::cos(45.0 * Degree);
  const double flatGap = 0.05;
  // The flip replaces the surface over the quad by the other pair of
  // triangles: allowed when both pairs are close, i.e. when the two
  // diagonals nearly meet (distance between their lines, relative to
  // the new diagonal; 0 for a planar quad), and when the new triangles
  // face the same way as the old pair. This does not depend on the
  // normals of thin triangles, so caps can be flipped away.
  const Vec3 n0 = AreaVector(xa, xb, xc), n1 = AreaVector(xb, xa, xd);
  const Vec3 m0 = AreaVector(xc, xa, xd), m1 = AreaVector(xd, xb, xc);
  const Vec3 across = (xb - xa).cross(xd - xc);
  const double gap = across.norm() > 0.0 ? std::abs((xc - xa).dot(across)) / across.norm() : 0.0;
  return !(gap > flatGap * std::min((xb - xa).norm(), (xd - xc).norm()) || CosAngle(m0, n0 + n1) < flat ||
    CosAngle(m1, n0 + n1) < flat || CosAngle(m0, m1) < flat);
}

void Remesher::ApplyFlip(
  FlipState& state, FlipState::EdgeTriangles::iterator edge, int t0, int t1, int a, int b, int c, int d)
{
  WorkMesh& w = this->Mesh;
  std::unordered_map<EdgeKey, std::array<int, 2>>& edges = state.edges;
  w.Tris[t0] = { c, a, d };
  w.Tris[t1] = { d, b, c };
  edges.erase(edge);
  edges[EdgeKeyOf(c, d)] = { t0, t1 };
  state.keys.push_back(EdgeKeyOf(c, d));
  for (int& t : edges[EdgeKeyOf(a, d)])
  {
    t = t == t1 ? t0 : t;
  }
  for (int& t : edges[EdgeKeyOf(b, c)])
  {
    t = t == t0 ? t1 : t;
  }
  --state.valence[a];
  --state.valence[b];
  ++state.valence[c];
  ++state.valence[d];
}

} // namespace remesher
} // namespace odt
