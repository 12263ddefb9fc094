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

double RobustOrientationRadius(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  double permanent;
  const double det = -detail::Orient3dDeterminant(a, b, c, d, permanent); // VTK sign
  const double la = (a - d).squaredNorm(), lb = (b - d).squaredNorm(), lc = (c - d).squaredNorm();
  const double lengths = la * lb * lc;
  if (!(det > 0.0) || !(det * det > RobustVolumeFactor * RobustVolumeFactor * lengths))
  {
    return -1.0; // not robustly positive (IsRobustlyPositive)
  }
  // Also keep the tet robustly positive: subtracting twice its factor from
  // g covers the growth of the edge product.
  const double product = std::sqrt(lengths);
  const double certain = det - 2.0 * detail::Orient3dBound * permanent;
  const double g = std::min(1.0, certain / product) - 2.0 * RobustVolumeFactor;
  if (!(g > 0.0))
  {
    return 0.0;
  }
  return OrientationFactor * g * std::sqrt(std::min({ la, lb, lc }));
}

double OrientationTolerance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return std::max(0.0, RobustOrientationRadius(a, b, c, d));
}

double InSphereRadius(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, double det,
  double permanent)
{
  const double certain = std::abs(det) - 2.0 * detail::InSphereBound * permanent;
  const double u[4] = { (a - e).squaredNorm(), (b - e).squaredNorm(), (c - e).squaredNorm(), (d - e).squaredNorm() };
  const double L2 = std::max({ u[0], u[1], u[2], u[3] });
  if (!(certain > 0.0) || !(L2 > 0.0))
  {
    return 0.0;
  }
  // |r_i|² = |u_i|² (1 + |u_i|²/L²) for the rows (u_i, |u_i|²/L).
  double product2 = 1.0, smallest2 = 4.0 * L2;
  for (double s : u)
  {
    const double r2 = s * (1.0 + s / L2);
    product2 *= r2;
    smallest2 = std::min(smallest2, r2);
  }
  if (!(product2 > 0.0))
  {
    return 0.0;
  }
  const double g = std::min(1.0, certain / std::sqrt(L2 * product2));
  return std::min(InSphereSlope * g, InSphereCap) * std::sqrt(smallest2) / InSphereRowGrowth;
}

double InSphereTolerance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e)
{
  double permanent;
  const double det = detail::InSphereDeterminant(a, b, c, d, e, permanent);
  return InSphereRadius(a, b, c, d, e, det, permanent);
}

} // namespace odt
