// SPDX-License-Identifier: BSD-3-Clause
#include "odtRelocationTolerance.h"

#include "odtPredicates.h"

#include <algorithm>
#include <cmath>

namespace odt
{

namespace
{
/// Orientation: ρ = OrientationFactor · g · min|r_i| (see the header).
constexpr double OrientationFactor = 1.0 / 8.0;
/// In-sphere: x = 6.5 ρ / min|r_i| is min(InSphereSlope · g, InSphereCap).
constexpr double InSphereRowGrowth = 6.5;
constexpr double InSphereSlope = 0.2;
constexpr double InSphereCap = 0.05;
}

double OrientationTolerance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  double permanent;
  const double det = detail::Orient3dDeterminant(a, b, c, d, permanent);
  const double certain = std::abs(det) - 2.0 * detail::Orient3dBound * permanent;
  const double ra = (a - d).norm(), rb = (b - d).norm(), rc = (c - d).norm();
  const double product = ra * rb * rc;
  if (!(certain > 0.0) || !(product > 0.0))
  {
    return 0.0;
  }
  // Also keep the tet robustly positive (IsRobustlyPositive): subtracting
  // twice its factor from g covers the growth of the edge product.
  const double g = std::min(1.0, certain / product) - 2.0 * RobustVolumeFactor;
  if (!(g > 0.0))
  {
    return 0.0;
  }
  return OrientationFactor * g * std::min({ ra, rb, rc });
}

double InSphereTolerance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e)
{
  double permanent;
  const double det = detail::InSphereDeterminant(a, b, c, d, e, permanent);
  const double certain = std::abs(det) - 2.0 * detail::InSphereBound * permanent;
  const double u[4] = { (a - e).squaredNorm(), (b - e).squaredNorm(), (c - e).squaredNorm(), (d - e).squaredNorm() };
  const double L2 = std::max({ u[0], u[1], u[2], u[3] });
  if (!(certain > 0.0) || !(L2 > 0.0))
  {
    return 0.0;
  }
  const double L = std::sqrt(L2);
  // |r_i| = |u_i| sqrt(1 + |u_i|²/L²) for the rows (u_i, |u_i|²/L).
  double product = 1.0, smallest = L * 2.0;
  for (double s : u)
  {
    const double r = std::sqrt(s * (1.0 + s / L2));
    product *= r;
    smallest = std::min(smallest, r);
  }
  if (!(product > 0.0))
  {
    return 0.0;
  }
  const double g = std::min(1.0, certain / L / product);
  return std::min(InSphereSlope * g, InSphereCap) * smallest / InSphereRowGrowth;
}

} // namespace odt
