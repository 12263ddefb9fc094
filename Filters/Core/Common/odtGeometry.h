// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtGeometry.h
 * @brief Small geometric helpers shared by the core: area vectors of
 *        triangles, signed volumes and circumcentres of tetrahedra in
 *        determinant form, closest points on segments and triangles, angles
 *        between vectors and of triangles.
 */
#ifndef odtGeometry_h
#define odtGeometry_h

#include "odtTypes.h"

#include <algorithm>
#include <cmath>

namespace odt
{

/// Twice the area vector of triangle abc: (b − a) × (c − a), along its normal.
inline Vec3 AreaVector(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return (b - a).cross(c - a);
}

/// Signed volume of (x0, x1, x2, x3); positive for VTK_TETRA orientation.
inline double SignedVolume(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3)
{
  return (x1 - x0).dot((x2 - x0).cross(x3 - x0)) / 6.0;
}

/// |τ|·(c_τ − x0) for the tetrahedron (x0, x1, x2, x3), from determinants:
/// (|a|² b×c + |b|² c×a + |c|² a×b) / 12 with a = x1 − x0, b = x2 − x0,
/// c = x3 − x0. Finite for flat tets, where c_τ itself is not: callers
/// that need c_τ keep the factor |τ| (no division by a near-zero volume).
inline Vec3 WeightedCircumcentreOffset(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3)
{
  const Vec3 a = x1 - x0, b = x2 - x0, c = x3 - x0;
  return (a.squaredNorm() * b.cross(c) + b.squaredNorm() * c.cross(a) + c.squaredNorm() * a.cross(b)) / 12.0;
}

/// Closest point to p on the segment ab (a when the segment is degenerate).
inline Vec3 ClosestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  if (!(l2 > 0.0))
  {
    return a;
  }
  const double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return a + t * ab;
}

/// Closest point to p on triangle abc (Ericson, Real-Time Collision
/// Detection, 5.1.5), by Voronoi regions of the vertices, edges and face.
inline Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
    return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
    return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// Angle between two vectors in [0, π], stable for small and large angles.
inline double Angle(const Vec3& u, const Vec3& v)
{
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

/// Cosine of the angle between two (unnormalised) vectors; -1 if one is zero.
inline double CosAngle(const Vec3& u, const Vec3& v)
{
  const double n = u.norm() * v.norm();
  return n > 0.0 ? u.dot(v) / n : -1.0;
}

/// Smallest angle of triangle abc, in radians.
inline double MinAngle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return std::min({ Angle(b - a, c - a), Angle(a - b, c - b), Angle(a - c, b - c) });
}

} // namespace odt

#endif
