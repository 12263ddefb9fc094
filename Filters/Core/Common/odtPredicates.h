// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtPredicates.h
 * @brief Exact orientation of four points (Shewchuk's orient3d, compiled
 *        into libtet) and the exact count of inverted tetrahedra.
 *
 * A floating-point determinant with Shewchuk's static error bound decides
 * most signs; the rest (nearly coplanar points: every flat face of a rotated
 * CAD part, a sliver whose vertices were rounded) are decided by the
 * adaptive exact stage orient3dadapt, which needs no bounding box.
 */
#ifndef odtPredicates_h
#define odtPredicates_h

#include "odtTypes.h"

#include <vector>

namespace odt
{

/// Sign of det[a − d, b − d, c − d], exactly: positive when d is below the
/// plane of a, b, c seen counter-clockwise from above, 0 when coplanar.
/// (A VTK_TETRA p0 p1 p2 p3 of positive volume has Orient3d < 0.)
int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Tetrahedra of `tets` whose volume is not positive (exactly: flat or
/// inverted), in VTK's orientation.
long long CountNonPositiveTets(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets);

} // namespace odt

#endif
