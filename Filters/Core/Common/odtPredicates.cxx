// SPDX-License-Identifier: BSD-3-Clause
#include "odtPredicates.h"

#include <tetgen.h> // exactinit(), compiled into TetGen

#include <cmath>
#include <mutex>

// Exported by libtet (predicates.cxx) but not declared in tetgen.h: the
// adaptive-precision stages, exact, without the static filter that depends
// on the bounding box last given to exactinit().
REAL orient3dadapt(REAL* pa, REAL* pb, REAL* pc, REAL* pd, REAL permanent);
REAL insphereadapt(REAL* pa, REAL* pb, REAL* pc, REAL* pd, REAL* pe, REAL permanent);

namespace odt
{
namespace
{

// Shewchuk's machine epsilon and the error-bound coefficients of the first
// (floating-point) stage of orient3d and insphere: a determinant whose
// magnitude is below coefficient * permanent may have the wrong sign.
constexpr double kEpsilon = 0x1p-53;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
constexpr double kInSphereBound = (16.0 + 224.0 * kEpsilon) * kEpsilon;

/// The adaptive stages need the splitter and epsilon that exactinit() sets
/// (machine constants; the box arguments only feed the static filter).
void InitialiseOnce()
{
  static std::once_flag initialised;
  std::call_once(initialised, [] { exactinit(0, 0, 0, 1.0, 1.0, 1.0); });
}

int Sign(double x)
{
  return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0);
}

} // namespace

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
  const double det = ad.z() * (bdxcdy - cdxbdy) + bd.z() * (cdxady - adxcdy) + cd.z() * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(ad.z()) +
    (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bd.z()) +
    (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cd.z());
  const double bound = kOrient3dBound * permanent;
  if (det > bound || det < -bound)
  {
    return Sign(det);
  }
  InitialiseOnce();
  double pa[3] = { a.x(), a.y(), a.z() }, pb[3] = { b.x(), b.y(), b.z() }, pc[3] = { c.x(), c.y(), c.z() },
         pd[3] = { d.x(), d.y(), d.z() };
  return Sign(orient3dadapt(pa, pb, pc, pd, permanent));
}

int InCircumsphere(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3, const Vec3& e)
{
  // Shewchuk's insphere(a, b, c, d, e) is positive when e is inside and
  // orient3d(a, b, c, d) > 0, i.e. for a negative SignedVolume.
  const int orientation = Orient3d(x0, x1, x2, x3);
  if (orientation == 0)
  {
    return 0;
  }
  const Vec3 ae = x0 - e, be = x1 - e, ce = x2 - e, de = x3 - e;
  const double aexbey = ae.x() * be.y(), bexaey = be.x() * ae.y();
  const double bexcey = be.x() * ce.y(), cexbey = ce.x() * be.y();
  const double cexdey = ce.x() * de.y(), dexcey = de.x() * ce.y();
  const double dexaey = de.x() * ae.y(), aexdey = ae.x() * de.y();
  const double aexcey = ae.x() * ce.y(), cexaey = ce.x() * ae.y();
  const double bexdey = be.x() * de.y(), dexbey = de.x() * be.y();
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;
  const double abc = ae.z() * bc - be.z() * ac + ce.z() * ab;
  const double bcd = be.z() * cd - ce.z() * bd + de.z() * bc;
  const double cda = ce.z() * da + de.z() * ac + ae.z() * cd;
  const double dab = de.z() * ab + ae.z() * bd + be.z() * da;
  const double alift = ae.squaredNorm(), blift = be.squaredNorm(), clift = ce.squaredNorm(),
               dlift = de.squaredNorm();
  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
  const double az = std::abs(ae.z()), bz = std::abs(be.z()), cz = std::abs(ce.z()), dz = std::abs(de.z());
  const double p_ab = std::abs(aexbey) + std::abs(bexaey), p_bc = std::abs(bexcey) + std::abs(cexbey);
  const double p_cd = std::abs(cexdey) + std::abs(dexcey), p_da = std::abs(dexaey) + std::abs(aexdey);
  const double p_ac = std::abs(aexcey) + std::abs(cexaey), p_bd = std::abs(bexdey) + std::abs(dexbey);
  const double permanent = ((p_cd * bz + p_bd * cz + p_bc * dz) * alift) +
    ((p_da * cz + p_ac * dz + p_cd * az) * blift) + ((p_ab * dz + p_bd * az + p_da * bz) * clift) +
    ((p_bc * az + p_ac * bz + p_ab * cz) * dlift);
  int sign = 0;
  const double bound = kInSphereBound * permanent;
  if (det > bound || det < -bound)
  {
    sign = Sign(det);
  }
  else
  {
    InitialiseOnce();
    double pa[3] = { x0.x(), x0.y(), x0.z() }, pb[3] = { x1.x(), x1.y(), x1.z() },
           pc[3] = { x2.x(), x2.y(), x2.z() }, pd[3] = { x3.x(), x3.y(), x3.z() }, pe[3] = { e.x(), e.y(), e.z() };
    sign = Sign(insphereadapt(pa, pb, pc, pd, pe, permanent));
  }
  return orientation > 0 ? sign : -sign;
}

} // namespace odt
