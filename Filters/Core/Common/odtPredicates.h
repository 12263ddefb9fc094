// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtPredicates.h
 * @brief Exact orientation and in-sphere signs (Shewchuk's adaptive
 *        predicates, compiled into libtet).
 *
 * Each predicate evaluates its determinant in floating point first, with
 * Shewchuk's a-priori error bound (Shewchuk 1997, "Adaptive precision
 * floating-point arithmetic and fast robust geometric predicates": the
 * coefficients of orient3d's and insphere's first stage). When the value is
 * smaller than the bound times the permanent, the sign is decided by the
 * adaptive stage of libtet (orient3dadapt, insphereadapt), which is exact
 * and does not use the static filter that exactinit() derives from a
 * bounding box (TetGen re-initialises that filter on every call, so it may
 * describe another point set than ours).
 */
#ifndef odtPredicates_h
#define odtPredicates_h

#include "odtTypes.h"

namespace odt
{

/// Sign of det[a − d, b − d, c − d], exactly: +1 when d is below the plane of
/// a, b, c seen counter-clockwise from above, 0 when the four are coplanar.
/// Note Orient3d(x0, x1, x2, x3) = −sign(SignedVolume(x0, x1, x2, x3)).
int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Sign of the volume of the tetrahedron (x0, x1, x2, x3), exactly: +1 for
/// the positive (VTK_TETRA) orientation of odt::TetMesh.
inline int TetOrientation(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3)
{
  return -Orient3d(x0, x1, x2, x3);
}

/// Whether e lies strictly inside (+1), on (0) or outside (−1) the
/// circumsphere of the tetrahedron (x0, x1, x2, x3), decided exactly. The
/// tetrahedron may have either orientation but must not be flat.
int InCircumsphere(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3, const Vec3& e);

} // namespace odt

#endif
