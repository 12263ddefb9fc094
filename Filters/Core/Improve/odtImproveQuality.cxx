// SPDX-License-Identifier: BSD-3-Clause
#include "odtImproveQuality.h"

#include "odtGeometry.h"

#include <algorithm>
#include <cmath>

namespace odt
{

QualityMeasure QualityMeasure::ForTargets(double minDegrees, double maxDegrees)
{
  const double toRadians = M_PI / 180.0;
  QualityMeasure m;
  m.obtuseFactor = std::clamp(std::sin(minDegrees * toRadians) / std::sin((180.0 - maxDegrees) * toRadians), 1e-3, 1.0);
  return m;
}

double QualityThreshold(double degrees)
{
  return std::sin(degrees * M_PI / 180.0);
}

void QualityMeasure::WeightedSines(
  const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3, double sines[6]) const
{
  const Vec3* x[4] = { &x0, &x1, &x2, &x3 };
  Vec3 normal[4]; // outward area vectors (×2) for a positive tetrahedron
  double area[4];
  for (int k = 0; k < 4; ++k)
  {
    const Vec3& a = *x[OppositeFaces[k][0]];
    normal[k] = (*x[OppositeFaces[k][1]] - a).cross(*x[OppositeFaces[k][2]] - a);
    area[k] = normal[k].norm();
  }
  const double volume6 = 6.0 * SignedVolume(x0, x1, x2, x3);
  for (int e = 0; e < 6; ++e)
  {
    const int k = TetEdgeOthers[e][0], l = TetEdgeOthers[e][1];
    const double denominator = area[k] * area[l];
    if (!(denominator > 0.0))
    {
      sines[e] = 0.0; // a degenerate face: the tetrahedron is flat
      continue;
    }
    const double length = (*x[TetEdges[e][0]] - *x[TetEdges[e][1]]).norm();
    // sin θ = 3 V l / (2 A_k A_l) with the areas A = |normal| / 2: 6V l / |n_k||n_l|.
    double s = volume6 * length / denominator;
    // Outward normals at an acute dihedral angle point away from each other.
    if (normal[k].dot(normal[l]) > 0.0)
    {
      s *= this->obtuseFactor;
    }
    sines[e] = std::clamp(s, -1.0, 1.0);
  }
}

double QualityMeasure::operator()(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3) const
{
  double sines[6];
  this->WeightedSines(x0, x1, x2, x3, sines);
  return *std::min_element(sines, sines + 6);
}

QualityProfile::QualityProfile(std::vector<double> qualities)
  : Sorted(std::move(qualities))
{
  std::sort(this->Sorted.begin(), this->Sorted.end());
}

QualityProfile QualityProfile::Of(
  const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets, const QualityMeasure& measure)
{
  std::vector<double> q;
  q.reserve(tets.size());
  for (const Tetrahedron& t : tets)
  {
    q.push_back(measure(points, t));
  }
  return QualityProfile(std::move(q));
}

bool QualityProfile::Improves(const QualityProfile& other) const
{
  const size_t n = std::min(this->Sorted.size(), other.Sorted.size());
  for (size_t i = 0; i < n; ++i)
  {
    const double a = this->Sorted[i], b = other.Sorted[i];
    const double tolerance = RelativeTolerance * std::max(std::abs(a), std::abs(b));
    if (a > b + tolerance)
    {
      return true;
    }
    if (a < b - tolerance)
    {
      return false;
    }
  }
  return false;
}

} // namespace odt
