// SPDX-License-Identifier: BSD-3-Clause
// The remesher's splits of long edges (odtRemesher.h).
#include "odtRemesher.h"

#include "odtGeometry.h"

namespace odt
{
namespace remesher
{

int Remesher::SplitLongEdges()
{
  WorkMesh& w = this->Mesh;
  const std::unordered_map<EdgeKey, int> midpoint = this->SplitPoints(this->EdgeNormals());
  std::vector<Triangle> tris;
  std::vector<int> patches;
  this->SplitTriangles(midpoint, tris, patches);
  const int splits = this->SplitFeatureEdges(midpoint);
  w.Tris.swap(tris);
  w.TriPatch.swap(patches);
  return splits;
}

std::unordered_map<EdgeKey, Vec3> Remesher::EdgeNormals() const
{
  const WorkMesh& w = this->Mesh;
  std::unordered_map<EdgeKey, Vec3> normals;
  for (const Triangle& t : w.Tris)
  {
    const Vec3 n = AreaVector(w.X[t[0]], w.X[t[1]], w.X[t[2]]);
    for (int i = 0; i < 3; ++i)
    {
      auto [it, inserted] = normals.try_emplace(EdgeKeyOf(t[i], t[(i + 1) % 3]), n);
      if (!inserted)
      {
        it->second += n;
      }
    }
  }
  return normals;
}

std::unordered_map<EdgeKey, int> Remesher::SplitPoints(const std::unordered_map<EdgeKey, Vec3>& normals)
{
  WorkMesh& w = this->Mesh;
  std::unordered_map<EdgeKey, int> midpoint;
  for (int t = 0; t < static_cast<int>(w.Tris.size()); ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const int a = w.Tris[t][i], b = w.Tris[t][(i + 1) % 3];
      const EdgeKey k = EdgeKeyOf(a, b);
      if (midpoint.count(k))
      {
        continue;
      }
      midpoint[k] = this->SplitPoint(a, b, k, w.TriPatch[t], normals);
    }
  }
  return midpoint;
}

int Remesher::SplitPoint(int a, int b, EdgeKey k, int patch, const std::unordered_map<EdgeKey, Vec3>& normals)
{
  WorkMesh& w = this->Mesh;
  const Vec3 m = 0.5 * (w.X[a] + w.X[b]);
  if ((w.X[a] - w.X[b]).norm() <= 4.0 / 3.0 * this->Size(m))
  {
    return -1;
  }
  auto f = w.Feature.find(k);
  const bool feature = f != w.Feature.end();
  const int owner = feature ? f->second : patch;
  const Vec3 q = this->ProjectMidpoint(m, feature, owner, normals.at(k));
  // A midpoint whose closest input point is far from it (the input
  // folds back there) would make longer edges, not shorter: keep the edge.
  if ((q - m).norm() > 0.25 * (w.X[a] - w.X[b]).norm())
  {
    return -1;
  }
  return w.AddVertex(q, feature ? SurfaceVertexKind::Feature : SurfaceVertexKind::Face, owner);
}

void Remesher::SplitTriangles(
  const std::unordered_map<EdgeKey, int>& midpoint, std::vector<Triangle>& tris, std::vector<int>& patches) const
{
  const WorkMesh& w = this->Mesh;
  tris.reserve(w.Tris.size() * 2);
  for (int t = 0; t < static_cast<int>(w.Tris.size()); ++t)
  {
    const Triangle& v = w.Tris[t];
    int m[3];
    int count = 0;
    for (int i = 0; i < 3; ++i)
    {
      m[i] = midpoint.at(EdgeKeyOf(v[i], v[(i + 1) % 3]));
      count += m[i] >= 0;
    }
    auto emit = [&](int a, int b, int c) {
      tris.push_back({ a, b, c });
      patches.push_back(w.TriPatch[t]);
    };
    if (count == 0)
    {
      emit(v[0], v[1], v[2]);
    }
    else if (count == 1)
    {
      const int i = m[0] >= 0 ? 0 : m[1] >= 0 ? 1 : 2;
      const int a = v[i], b = v[(i + 1) % 3], c = v[(i + 2) % 3], mid = m[i];
      emit(a, mid, c);
      emit(mid, b, c);
    }
    else if (count == 2)
    {
      const int j = m[0] < 0 ? 0 : m[1] < 0 ? 1 : 2; // the edge not split is (c, a)
      const int c = v[j], a = v[(j + 1) % 3], b = v[(j + 2) % 3];
      const int m0 = m[(j + 1) % 3], m1 = m[(j + 2) % 3]; // on (a, b) and (b, c)
      emit(m0, b, m1);
      if ((w.X[a] - w.X[m1]).squaredNorm() < (w.X[m0] - w.X[c]).squaredNorm())
      {
        emit(a, m0, m1);
        emit(a, m1, c);
      }
      else
      {
        emit(a, m0, c);
        emit(m0, m1, c);
      }
    }
    else
    {
      emit(v[0], m[0], m[2]);
      emit(m[0], v[1], m[1]);
      emit(m[2], m[1], v[2]);
      emit(m[0], m[1], m[2]);
    }
  }
}

int Remesher::SplitFeatureEdges(const std::unordered_map<EdgeKey, int>& midpoint)
{
  WorkMesh& w = this->Mesh;
  int splits = 0;
  for (const auto& [k, mid] : midpoint)
  {
    if (mid < 0)
    {
      continue;
    }
    ++splits;
    auto f = w.Feature.find(k);
    if (f != w.Feature.end())
    {
      const int curve = f->second;
      const int a = EdgeKeyFirst(k), b = EdgeKeySecond(k);
      w.Feature.erase(f);
      w.Feature[EdgeKeyOf(a, mid)] = curve;
      w.Feature[EdgeKeyOf(mid, b)] = curve;
    }
  }
  return splits;
}

} // namespace remesher
} // namespace odt
