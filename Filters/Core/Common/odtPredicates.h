// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtPredicates.h
 * @brief Exact orientation and in-sphere signs (Shewchuk's adaptive
 *        predicates, compiled into libtet), behind one floating-point filter
 *        and one initialisation for the whole core.
 *
 * Why not call libtet's orient3d()/insphere() directly: TetGen calls
 * exactinit() at every tetrahedralize() with the bounding box of that call's
 * input, and orient3d()/insphere() then use a *static* filter sized for that
 * box. A later call on other coordinates (a small region, the unit box, a
 * surface in user units) could get a wrong sign from that filter. Here each
 * sign is decided by Shewchuk's dynamic error bound for the very points
 * given (errbound = coefficient × permanent) and, when that does not
 * certify it, by the adaptive stages orient3dadapt()/insphereadapt(), which
 * are exact and use only exactinit()'s machine constants (the same values
 * whoever calls exactinit()). The one exactinit() call is made here, once,
 * thread safe.
 *
 * Conventions. Orient3d and InSphere keep Shewchuk's signs. The rest of the
 * core orients tetrahedra as VTK does (det(b − a, c − a, d − a) > 0, see
 * odt::TetMesh); TetOrientation and InTetCircumsphere are the same tests in
 * that convention.
 */
#ifndef odtPredicates_h
#define odtPredicates_h

#include "odtTypes.h"

#include <cmath>
#include <vector>

namespace odt
{

namespace detail
{
/// Shewchuk's machine epsilon (half an ulp of 1) and the static parts of his
/// error bounds: a determinant whose magnitude exceeds coefficient ×
/// permanent has the sign of its floating-point value.
constexpr double PredicateEpsilon = 0x1p-53;
constexpr double Orient3dBound = (7.0 + 56.0 * PredicateEpsilon) * PredicateEpsilon;
constexpr double InSphereBound = (16.0 + 224.0 * PredicateEpsilon) * PredicateEpsilon;

/// The adaptive (exact) stages, for when the filter does not decide.
double Orient3dAdaptive(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double permanent);
double InSphereAdaptive(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, double permanent);

/// Floating-point det[a − d; b − d; c − d] and its permanent (the same
/// expression with absolute values), as in Shewchuk's orient3d().
inline double Orient3dDeterminant(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double& permanent)
{
  const double adx = a.x() - d.x(), bdx = b.x() - d.x(), cdx = c.x() - d.x();
  const double ady = a.y() - d.y(), bdy = b.y() - d.y(), cdy = c.y() - d.y();
  const double adz = a.z() - d.z(), bdz = b.z() - d.z(), cdz = c.z() - d.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
    (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) + (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  return adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
}

/// Floating-point in-sphere determinant and its permanent, as in
/// Shewchuk's insphere().
inline double InSphereDeterminant(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, double& permanent)
{
  const double aex = a.x() - e.x(), bex = b.x() - e.x(), cex = c.x() - e.x(), dex = d.x() - e.x();
  const double aey = a.y() - e.y(), bey = b.y() - e.y(), cey = c.y() - e.y(), dey = d.y() - e.y();
  const double aez = a.z() - e.z(), bez = b.z() - e.z(), cez = c.z() - e.z(), dez = d.z() - e.z();
  const double aexbey = aex * bey, bexaey = bex * aey, ab = aexbey - bexaey;
  const double bexcey = bex * cey, cexbey = cex * bey, bc = bexcey - cexbey;
  const double cexdey = cex * dey, dexcey = dex * cey, cd = cexdey - dexcey;
  const double dexaey = dex * aey, aexdey = aex * dey, da = dexaey - aexdey;
  const double aexcey = aex * cey, cexaey = cex * aey, ac = aexcey - cexaey;
  const double bexdey = bex * dey, dexbey = dex * bey, bd = bexdey - dexbey;
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;
  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;
  const double aezp = std::abs(aez), bezp = std::abs(bez), cezp = std::abs(cez), dezp = std::abs(dez);
  const double aexbeyp = std::abs(aexbey), bexaeyp = std::abs(bexaey), bexceyp = std::abs(bexcey);
  const double cexbeyp = std::abs(cexbey), cexdeyp = std::abs(cexdey), dexceyp = std::abs(dexcey);
  const double dexaeyp = std::abs(dexaey), aexdeyp = std::abs(aexdey), aexceyp = std::abs(aexcey);
  const double cexaeyp = std::abs(cexaey), bexdeyp = std::abs(bexdey), dexbeyp = std::abs(dexbey);
  permanent = ((cexdeyp + dexceyp) * bezp + (dexbeyp + bexdeyp) * cezp + (bexceyp + cexbeyp) * dezp) * alift +
    ((dexaeyp + aexdeyp) * cezp + (aexceyp + cexaeyp) * dezp + (cexdeyp + dexceyp) * aezp) * blift +
    ((aexbeyp + bexaeyp) * dezp + (bexdeyp + dexbeyp) * aezp + (dexaeyp + aexdeyp) * bezp) * clift +
    ((bexceyp + cexbeyp) * aezp + (cexaeyp + aexceyp) * bezp + (aexbeyp + bexaeyp) * cezp) * dlift;
  return (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
}
} // namespace detail

/// Shewchuk's sign of det[a − d; b − d; c − d]: +1 when d lies below the
/// plane of a, b, c (a, b, c counter-clockwise seen from above), −1 above,
/// 0 coplanar. Exact.
inline int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  double permanent;
  double det = detail::Orient3dDeterminant(a, b, c, d, permanent);
  const double bound = detail::Orient3dBound * permanent;
  if (!(det > bound || -det > bound))
  {
    det = detail::Orient3dAdaptive(a, b, c, d, permanent);
  }
  return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
}

/// Shewchuk's in-sphere sign: for Orient3d(a, b, c, d) > 0, +1 when e lies
/// inside the sphere through a, b, c, d, −1 outside, 0 on it. Exact.
inline int InSphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e)
{
  double permanent;
  double det = detail::InSphereDeterminant(a, b, c, d, e, permanent);
  const double bound = detail::InSphereBound * permanent;
  if (!(det > bound || -det > bound))
  {
    det = detail::InSphereAdaptive(a, b, c, d, e, permanent);
  }
  return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
}

/// +1 when (a, b, c, d) is positively oriented in the VTK sense
/// (det(b − a, c − a, d − a) > 0), −1 when inverted, 0 flat. Exact.
inline int TetOrientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return -Orient3d(a, b, c, d);
}

/// For a positively oriented (VTK sense) tetrahedron (a, b, c, d): +1 when e
/// is strictly inside its circumsphere, −1 outside, 0 on it. Exact.
inline int InTetCircumsphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e)
{
  return InSphere(b, a, c, d, e);
}

/// Flatness below which a tet does not count as positively oriented for
/// meshing: 6|τ| ≤ RobustVolumeFactor · |a − d||b − d||c − d|. Such tets are
/// flat up to rounding (e.g. the four corners of a planar boundary quad,
/// exactly coplanar but for the rounding of their coordinates), and a
/// floating-point volume or quality of them may have either sign. Far above
/// rounding (1e4 × machine epsilon), far below any tet TetGen outputs
/// (measured: 5e-3 and more on random points in the cube, torus, L-shape).
constexpr double RobustVolumeFactor = 1e-12;

/// Whether (a, b, c, d) is positively oriented (VTK sense) by more than
/// rounding: det(b − a, c − a, d − a) > RobustVolumeFactor · |a − d||b − d||c − d|.
/// The sign of such a floating-point determinant is certain, so no exact
/// stage is needed.
inline bool IsRobustlyPositive(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  double permanent;
  const double det = -detail::Orient3dDeterminant(a, b, c, d, permanent);
  if (!(det > 0.0))
  {
    return false;
  }
  const double lengths = (a - d).squaredNorm() * (b - d).squaredNorm() * (c - d).squaredNorm();
  return det * det > RobustVolumeFactor * RobustVolumeFactor * lengths;
}

/// Tetrahedra of `tets` that are flat or inverted in the VTK sense, decided
/// exactly (the output's last check: rounding points to the input's
/// coordinates can flip a flat tet).
inline long long CountNonPositiveTets(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets)
{
  long long count = 0;
  for (const Tetrahedron& t : tets)
  {
    count += TetOrientation(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) <= 0;
  }
  return count;
}

} // namespace odt

#endif
