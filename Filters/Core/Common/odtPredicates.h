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

#include <algorithm>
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

/// A bound of Shewchuk's in-sphere error bound from the largest coordinate
/// difference M (|a − e|, ... componentwise ≤ M): his permanent is at most
/// 72 M⁵ (4 lifts ≤ 3M², each times 3 terms ≤ 2M²·M), so InSphereBound ×
/// permanent ≤ 1.28e-13 M⁵ (rounded up for the rounding of M⁵). Cheaper than
/// the permanent; looser, so the permanent decides what it leaves.
constexpr double InSphereStaticFactor = 1.3e-13;

/// The intermediate values of Shewchuk's insphere(): the differences to e,
/// their 2×2 products, the lifts, and the determinant, evaluated exactly as
/// he does (so that his error bound applies).
struct InSphereTerms
{
  double aez, bez, cez, dez;
  double aexbey, bexaey, bexcey, cexbey, cexdey, dexcey, dexaey, aexdey, aexcey, cexaey, bexdey, dexbey;
  double alift, blift, clift, dlift;
  double largestDifference; ///< M: the largest |coordinate difference|
  double det;
};

inline InSphereTerms EvaluateInSphere(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e)
{
  InSphereTerms t;
  const double aex = a.x() - e.x(), bex = b.x() - e.x(), cex = c.x() - e.x(), dex = d.x() - e.x();
  const double aey = a.y() - e.y(), bey = b.y() - e.y(), cey = c.y() - e.y(), dey = d.y() - e.y();
  t.aez = a.z() - e.z(), t.bez = b.z() - e.z(), t.cez = c.z() - e.z(), t.dez = d.z() - e.z();
  t.aexbey = aex * bey, t.bexaey = bex * aey;
  t.bexcey = bex * cey, t.cexbey = cex * bey;
  t.cexdey = cex * dey, t.dexcey = dex * cey;
  t.dexaey = dex * aey, t.aexdey = aex * dey;
  t.aexcey = aex * cey, t.cexaey = cex * aey;
  t.bexdey = bex * dey, t.dexbey = dex * bey;
  const double ab = t.aexbey - t.bexaey, bc = t.bexcey - t.cexbey, cd = t.cexdey - t.dexcey;
  const double da = t.dexaey - t.aexdey, ac = t.aexcey - t.cexaey, bd = t.bexdey - t.dexbey;
  const double abc = t.aez * bc - t.bez * ac + t.cez * ab;
  const double bcd = t.bez * cd - t.cez * bd + t.dez * bc;
  const double cda = t.cez * da + t.dez * ac + t.aez * cd;
  const double dab = t.dez * ab + t.aez * bd + t.bez * da;
  t.alift = aex * aex + aey * aey + t.aez * t.aez;
  t.blift = bex * bex + bey * bey + t.bez * t.bez;
  t.clift = cex * cex + cey * cey + t.cez * t.cez;
  t.dlift = dex * dex + dey * dey + t.dez * t.dez;
  t.largestDifference = std::max({ std::abs(aex), std::abs(bex), std::abs(cex), std::abs(dex), std::abs(aey),
    std::abs(bey), std::abs(cey), std::abs(dey), std::abs(t.aez), std::abs(t.bez), std::abs(t.cez),
    std::abs(t.dez) });
  t.det = (t.dlift * abc - t.clift * dab) + (t.blift * cda - t.alift * bcd);
  return t;
}

/// Floating-point in-sphere determinant and its permanent, as in
/// Shewchuk's insphere().
inline double InSphereDeterminant(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, double& permanent)
{
  const InSphereTerms t = EvaluateInSphere(a, b, c, d, e);
  const double aezp = std::abs(t.aez), bezp = std::abs(t.bez), cezp = std::abs(t.cez), dezp = std::abs(t.dez);
  const double aexbeyp = std::abs(t.aexbey), bexaeyp = std::abs(t.bexaey), bexceyp = std::abs(t.bexcey);
  const double cexbeyp = std::abs(t.cexbey), cexdeyp = std::abs(t.cexdey), dexceyp = std::abs(t.dexcey);
  const double dexaeyp = std::abs(t.dexaey), aexdeyp = std::abs(t.aexdey), aexceyp = std::abs(t.aexcey);
  const double cexaeyp = std::abs(t.cexaey), bexdeyp = std::abs(t.bexdey), dexbeyp = std::abs(t.dexbey);
  permanent = ((cexdeyp + dexceyp) * bezp + (dexbeyp + bexdeyp) * cezp + (bexceyp + cexbeyp) * dezp) * t.alift +
    ((dexaeyp + aexdeyp) * cezp + (aexceyp + cexaeyp) * dezp + (cexdeyp + dexceyp) * aezp) * t.blift +
    ((aexbeyp + bexaeyp) * dezp + (bexdeyp + dexbeyp) * aezp + (dexaeyp + aexdeyp) * bezp) * t.clift +
    ((bexceyp + cexbeyp) * aezp + (cexaeyp + aexceyp) * bezp + (aexbeyp + bexaeyp) * cezp) * t.dlift;
  return t.det;
}

/// The same determinant with the static bound InSphereStaticFactor · M⁵
/// instead of the permanent.
inline double InSphereDeterminantStatic(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, double& bound)
{
  const InSphereTerms t = EvaluateInSphere(a, b, c, d, e);
  const double m2 = t.largestDifference * t.largestDifference;
  bound = InSphereStaticFactor * m2 * m2 * t.largestDifference;
  return t.det;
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
