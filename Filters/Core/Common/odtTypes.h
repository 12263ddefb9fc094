// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTypes.h
 * @brief Plain data types shared by the ODT mesh-generation core.
 *
 * The core (everything under Filters/Core) is plain C++17 with Eigen and
 * TetGen only: no VTK types, so it can be tested and reused without VTK.
 * All geometry handled by the core is expressed in *normalised* coordinates
 * (the input's bounding box mapped into the unit box, see odt::Normalisation)
 * so that tolerances and the annealing temperature do not depend on the
 * user's units.
 */
#ifndef odtTypes_h
#define odtTypes_h

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace odt
{

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<int, 3>;
using Tetrahedron = std::array<int, 4>;

/// An undirected edge (a, b) as one number, the smaller index first.
using EdgeKey = std::uint64_t;
inline EdgeKey EdgeKeyOf(int a, int b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<EdgeKey>(a) << 32) | static_cast<EdgeKey>(static_cast<std::uint32_t>(b));
}
/// The smaller and the larger vertex of an EdgeKeyOf.
inline int EdgeKeyFirst(EdgeKey k)
{
  return static_cast<int>(k >> 32);
}
inline int EdgeKeySecond(EdgeKey k)
{
  return static_cast<int>(k & 0xffffffffu);
}

/// A closed triangle surface: the boundary of the domain.
struct SurfaceMesh
{
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
};

/**
 * A tetrahedral mesh whose first `numberOfBoundaryPoints` points are the
 * (locked) boundary vertices, in the order of the input surface, followed by
 * the free interior points. Tetrahedra are positively oriented:
 * det(p1 - p0, p2 - p0, p3 - p0) > 0, which is VTK's VTK_TETRA convention.
 */
struct TetMesh
{
  std::vector<Vec3> points;
  std::vector<Tetrahedron> tets;
  int numberOfBoundaryPoints = 0;
};

/**
 * Affine map between the user's coordinates and the normalised unit box:
 * x_normalised = (x - center) / scale, with scale the largest bounding-box
 * extent, so the domain fits in [-0.5, 0.5]^3.
 */
struct Normalisation
{
  Vec3 center = Vec3::Zero();
  double scale = 1.0;

  static Normalisation FromPoints(const std::vector<Vec3>& points);
  Vec3 ToUnit(const Vec3& x) const { return (x - center) / scale; }
  Vec3 FromUnit(const Vec3& u) const { return center + scale * u; }
};

} // namespace odt

#endif
