// SPDX-License-Identifier: BSD-3-Clause
#include "odtPredicates.h"

#include <tetgen.h> // Shewchuk's exact predicates, compiled into TetGen

#include <cmath>
#include <mutex>

// Exported by libtet (predicates.cxx) but not declared in tetgen.h: the
// adaptive-precision stage of orient3d, exact, without the static filter
// that depends on the bounding box last given to exactinit().
REAL orient3dadapt(REAL* pa, REAL* pb, REAL* pc, REAL* pd, REAL permanent);

namespace odt
{
namespace
{
// Shewchuk's machine epsilon and static error-bound coefficient: a
// determinant whose magnitude is below it times the permanent may have the
// wrong sign.
constexpr double kEpsilon = 0x1p-53;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
}

int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 ad = a - d;
  const Vec3 bd = b - d;
  const Vec3 cd = c - d;
  const double bdxcdy = bd.x() * cd.y();
  const double cdxbdy = cd.x() * bd.y();
  const double cdxady = cd.x() * ad.y();
  const double adxcdy = ad.x() * cd.y();
  const double adxbdy = ad.x() * bd.y();
  const double bdxady = bd.x() * ad.y();
  const double det =
    ad.z() * (bdxcdy - cdxbdy) + bd.z() * (cdxady - adxcdy) + cd.z() * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(ad.z()) +
    (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bd.z()) +
    (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cd.z());
  const double bound = kOrient3dBound * permanent;
  if (det > bound)
  {
    return 1;
  }
  if (det < -bound)
  {
    return -1;
  }
  // Nearly coplanar: decide exactly.
  static std::once_flag initialised;
  std::call_once(initialised, [] { exactinit(0, 0, 0, 1.0, 1.0, 1.0); });
  double pa[3] = { a.x(), a.y(), a.z() }, pb[3] = { b.x(), b.y(), b.z() }, pc[3] = { c.x(), c.y(), c.z() },
         pd[3] = { d.x(), d.y(), d.z() };
  const double exact = orient3dadapt(pa, pb, pc, pd, permanent);
  return exact > 0.0 ? 1 : (exact < 0.0 ? -1 : 0);
}

long long CountNonPositiveTets(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets)
{
  long long count = 0;
  for (const Tetrahedron& t : tets)
  {
    count += Orient3d(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) >= 0;
  }
  return count;
}

} // namespace odt
