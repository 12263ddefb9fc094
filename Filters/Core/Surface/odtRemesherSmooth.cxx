// SPDX-License-Identifier: BSD-3-Clause
// The remesher's Lloyd relaxation and its first jitter (odtRemesher.h).
#include "odtRemesher.h"

#include "odtGeometry.h"
#include "odtRandom.h"

namespace odt
{
namespace remesher
{

void Remesher::Relax()
{
  WorkMesh& w = this->Mesh;
  const auto vt = w.VertexTriangles();
  const int nv = static_cast<int>(w.X.size());
  std::vector<Vec3> triArea(w.Tris.size()), triCentroid(w.Tris.size());
  for (std::size_t t = 0; t < w.Tris.size(); ++t)
  {
    const Triangle& tri = w.Tris[t];
    triArea[t] = AreaVector(w.X[tri[0]], w.X[tri[1]], w.X[tri[2]]);
    triCentroid[t] = (w.X[tri[0]] + w.X[tri[1]] + w.X[tri[2]]) / 3.0;
  }
  std::vector<Vec3> next = w.X;
  for (int v = 0; v < nv; ++v)
  {
    if (!w.Alive[v] || vt[v].empty() || w.Kind[v] == SurfaceVertexKind::Corner)
    {
      continue;
    }
    if (w.Kind[v] == SurfaceVertexKind::Face)
    {
      this->RelaxFaceVertex(v, vt[v], triArea, triCentroid, next[v]);
    }
    else
    {
      this->RelaxFeatureVertex(v, vt[v], next[v]);
    }
  }
  this->ApplyMoves(next);
}

void Remesher::RelaxFaceVertex(int v, const std::vector<int>& star, const std::vector<Vec3>& triArea,
  const std::vector<Vec3>& triCentroid, Vec3& moved) const
{
  const WorkMesh& w = this->Mesh;
  Vec3 g = Vec3::Zero(), n = Vec3::Zero();
  double mass = 0.0;
  for (int t : star)
  {
    // The part of t in v's barycentric dual cell (v, the two edge
    // midpoints, the centroid): area |t|/3, centroid (22v + 7a + 7b)/36.
    const Vec3 part = (15.0 * w.X[v] + 21.0 * triCentroid[t]) / 36.0;
    const double m = triArea[t].norm() * this->Size.Density.Evaluate(part);
    g += m * part;
    mass += m;
    n += triArea[t];
  }
  if (!(mass > 0.0) || !(n.norm() > 0.0))
  {
    return;
  }
  n.normalize();
  Vec3 d = g / mass - w.X[v];
  d -= n.dot(d) * n;
  this->ProjectRelaxed(w.X[v] + d, w.Owner[v], n, moved);
}

void Remesher::RelaxFeatureVertex(int v, const std::vector<int>& star, Vec3& moved) const
{
  const WorkMesh& w = this->Mesh;
  int ends[2] = { -1, -1 }, found = 0;
  for (int t : star)
  {
    for (int x : w.Tris[t])
    {
      if (x != v && x != ends[0] && found < 2 && w.Feature.count(EdgeKeyOf(v, x)))
      {
        ends[found++] = x;
      }
    }
  }
  if (found != 2)
  {
    return;
  }
  Vec3 g = Vec3::Zero();
  double mass = 0.0;
  for (int e : ends)
  {
    const Vec3 half = 0.5 * (w.X[v] + w.X[e]);   // the dual cell ends halfway
    const Vec3 centre = 0.5 * (w.X[v] + half);   // centroid of that half-edge
    const double m = (half - w.X[v]).norm() * this->Size.Density.Evaluate(centre);
    g += m * centre;
    mass += m;
  }
  if (mass > 0.0)
  {
    moved = this->Reference.ProjectToCurve(g / mass, w.Owner[v]);
  }
}

void Remesher::ApplyMoves(std::vector<Vec3>& next)
{
  WorkMesh& w = this->Mesh;
  for (int round = 0; round < 4; ++round)
  {
    bool undone = false;
    for (const Triangle& tri : w.Tris)
    {
      const Vec3 before = AreaVector(w.X[tri[0]], w.X[tri[1]], w.X[tri[2]]);
      const Vec3 after = AreaVector(next[tri[0]], next[tri[1]], next[tri[2]]);
      if (CosAngle(before, after) < 0.5)
      {
        for (int x : tri)
        {
          undone = undone || next[x] != w.X[x];
          next[x] = w.X[x];
        }
      }
    }
    if (!undone)
    {
      break;
    }
  }
  w.X.swap(next);
}

void Remesher::Jitter()
{
  WorkMesh& w = this->Mesh;
  Random random(20090101);
  std::vector<Vec3> next = w.X;
  const std::vector<Vec3> normals = this->VertexNormals();
  for (std::size_t v = 0; v < w.X.size(); ++v)
  {
    const Vec3 offset(random.Uniform(-1.0, 1.0), random.Uniform(-1.0, 1.0), random.Uniform(-1.0, 1.0));
    if (w.Alive[v] && w.Kind[v] == SurfaceVertexKind::Face)
    {
      next[v] = this->ProjectFace(w.Owner[v], w.X[v] + 0.2 * this->Size(w.X[v]) * offset, normals[v]);
    }
  }
  this->ApplyMoves(next);
}

std::vector<Vec3> Remesher::VertexNormals() const
{
  const WorkMesh& w = this->Mesh;
  std::vector<Vec3> normals(w.X.size(), Vec3::Zero());
  for (const Triangle& t : w.Tris)
  {
    const Vec3 n = AreaVector(w.X[t[0]], w.X[t[1]], w.X[t[2]]);
    for (int v : t)
    {
      normals[v] += n;
    }
  }
  return normals;
}

} // namespace remesher
} // namespace odt
