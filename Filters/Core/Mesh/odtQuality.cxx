// SPDX-License-Identifier: BSD-3-Clause
#include "odtQuality.h"

#include "odtConstants.h"
#include "odtGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace odt
{

TetQuality ComputeTetQuality(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3)
{
  TetQuality q;
  const Vec3* x[4] = { &x0, &x1, &x2, &x3 };
  q.volume = SignedVolume(x0, x1, x2, x3);
  // Outward (for positive orientation) area vectors of the face opposite k.
  Vec3 normal[4];
  double area = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    const Vec3& a = *x[(k + 1) % 4];
    const Vec3& b = *x[(k + 2) % 4];
    const Vec3& c = *x[(k + 3) % 4];
    Vec3 nrm = 0.5 * (b - a).cross(c - a);
    // Point away from the opposite vertex.
    if (nrm.dot(*x[k] - a) > 0.0)
    {
      nrm = -nrm;
    }
    normal[k] = nrm;
    area += nrm.norm();
  }
  const Vec3 n12 = 12.0 * WeightedCircumcentreOffset(x0, x1, x2, x3);
  const double denom = area * n12.norm();
  q.radiusRatio = denom > 0.0 ? std::clamp(108.0 * q.volume * q.volume / denom, 0.0, 1.0) : 0.0;
  if (q.volume <= 0.0)
  {
    q.radiusRatio = 0.0;
  }
  q.minDihedral = 180.0;
  q.maxDihedral = 0.0;
  // The edge shared by faces k and l has dihedral angle π − angle(n_k, n_l).
  for (int k = 0; k < 4; ++k)
  {
    for (int l = k + 1; l < 4; ++l)
    {
      const double nn = normal[k].norm() * normal[l].norm();
      double angle = 0.0;
      if (nn > 0.0)
      {
        const double c = std::clamp(normal[k].dot(normal[l]) / nn, -1.0, 1.0);
        angle = 180.0 - std::acos(c) * 180.0 / Pi;
      }
      q.minDihedral = std::min(q.minDihedral, angle);
      q.maxDihedral = std::max(q.maxDihedral, angle);
    }
  }
  return q;
}

MeshQuality MeasureQuality(const TetMesh& mesh, double sliverBound)
{
  MeshQuality m;
  QualitySummary& s = m.summary;
  s.vertices = static_cast<int>(mesh.points.size());
  s.tets = static_cast<int>(mesh.tets.size());
  s.sliverBound = sliverBound;
  m.tets.resize(mesh.tets.size());
  if (mesh.tets.empty())
  {
    return m;
  }
  s.minRadiusRatio = std::numeric_limits<double>::infinity();
  s.minDihedral = 180.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < mesh.tets.size(); ++i)
  {
    const Tetrahedron& t = mesh.tets[i];
    const TetQuality q =
      ComputeTetQuality(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    m.tets[i] = q;
    sum += q.radiusRatio;
    s.minRadiusRatio = std::min(s.minRadiusRatio, q.radiusRatio);
    s.minDihedral = std::min(s.minDihedral, q.minDihedral);
    s.maxDihedral = std::max(s.maxDihedral, q.maxDihedral);
    s.slivers10 += q.minDihedral < 10.0;
    s.slivers20 += q.minDihedral < 20.0;
    s.totalVolume += q.volume;
    s.nonPositive += q.volume <= 0.0;
    if (q.minDihedral < sliverBound)
    {
      ++s.slivers;
      s.lockedSlivers +=
        std::all_of(t.begin(), t.end(), [&](int v) { return v < mesh.numberOfBoundaryPoints; });
    }
  }
  s.meanRadiusRatio = sum / mesh.tets.size();
  return m;
}

QualitySummary SummarizeQuality(const TetMesh& mesh, double sliverBound)
{
  return MeasureQuality(mesh, sliverBound).summary;
}

namespace
{
constexpr double Degree = Pi / 180.0;
} // namespace

std::vector<double> TriangleMinAngles(const SurfaceMesh& surface)
{
  std::vector<double> angles;
  angles.reserve(surface.triangles.size());
  for (const Triangle& t : surface.triangles)
  {
    angles.push_back(MinAngle(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]) / Degree);
  }
  return angles;
}

TriangleAngleSummary SummarizeTriangleAngles(const SurfaceMesh& surface)
{
  TriangleAngleSummary s;
  s.triangles = static_cast<int>(surface.triangles.size());
  if (s.triangles == 0)
  {
    return s;
  }
  s.minAngle = 180.0;
  double sum = 0.0;
  for (const Triangle& t : surface.triangles)
  {
    const Vec3 &a = surface.points[t[0]], &b = surface.points[t[1]], &c = surface.points[t[2]];
    const double angles[3] = { Angle(b - a, c - a) / Degree, Angle(a - b, c - b) / Degree,
      Angle(a - c, b - c) / Degree };
    const double lo = std::min({ angles[0], angles[1], angles[2] });
    s.minAngle = std::min(s.minAngle, lo);
    s.maxAngle = std::max({ s.maxAngle, angles[0], angles[1], angles[2] });
    s.below30 += lo < 30.0;
    sum += lo;
  }
  s.meanMinAngle = sum / s.triangles;
  return s;
}

} // namespace odt
