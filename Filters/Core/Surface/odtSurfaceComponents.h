// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSurfaceComponents.h
 * @brief Several bodies and cavities: the closed components of a boundary
 *        surface, how they nest, and the points that tell TetGen and the
 *        mesher which regions are solid.
 *
 * A valid boundary (CheckAndRepairSurface) may have several closed,
 * edge-connected components. They are disjoint closed surfaces, so they
 * nest: B is inside A when A's winding number at a vertex of B is ±1 (exact
 * for disjoint closed surfaces, whatever A's orientation). The depth of a
 * component is 1 + the number of components around it:
 * - odd depth: the outer boundary of a solid region (it faces outward);
 * - even depth: the boundary of a cavity (a hole) of the solid region of its
 *   parent (it faces inward, into the cavity, i.e. out of the material).
 * Solid region k is the space inside the k-th odd-depth component and
 * outside its children; each cavity is a hole, and inside a cavity another
 * body may sit (depth 3), and so on. Two disjoint bodies are two regions.
 *
 * A constrained Delaunay tetrahedralisation of all components fills the
 * cavities too (TetGen removes only what is connected to the outside of
 * the convex hull): it needs one hole point inside each cavity. Each
 * component's `innerPoint` is such a point for its inner side: the midpoint
 * between the centroid of one of its triangles and the first surface hit by
 * the ray from there into the component, taken from the candidate
 * triangles (the largest) whose midpoint is farthest from every triangle,
 * so it is well inside, never on or near a constraint.
 */
#ifndef odtSurfaceComponents_h
#define odtSurfaceComponents_h

#include "odtTypes.h"

#include <string>
#include <vector>

namespace odt
{

/// One closed component of a boundary surface.
struct SurfaceComponent
{
  /// 1 for an outermost component; odd: bounds a solid, even: bounds a cavity.
  int depth = 1;
  /// The component directly around this one, or -1.
  int parent = -1;
  /// The solid region this component bounds: its own for odd depth, its
  /// parent's for even depth (a cavity is a hole of its parent's region).
  int region = -1;
  /// Triangles of the component.
  int triangles = 0;
  /// Volume enclosed by the component alone (positive).
  double volume = 0.0;
  /// A point strictly inside the component and outside all its children:
  /// a region point for odd depth, a hole point for even depth.
  Vec3 innerPoint = Vec3::Zero();
  /// Distance from innerPoint to the nearest triangle of the whole surface.
  double clearance = 0.0;

  bool IsCavity() const { return this->depth % 2 == 0; }
};

/// The components of a surface and their nesting.
struct SurfaceNesting
{
  /// Empty when the analysis succeeded, otherwise why not.
  std::string error;
  /// Per triangle: its component.
  std::vector<int> componentOfTriangle;
  std::vector<SurfaceComponent> components;
  /// Number of solid regions (odd-depth components).
  int regions = 0;

  /// One point inside each cavity (TetGen's hole points), in component order.
  std::vector<Vec3> HolePoints() const;
  /// Per triangle: the solid region it bounds.
  std::vector<int> RegionOfTriangles() const;
  /// Volume of each solid region: its outer component's volume minus its
  /// cavities'.
  std::vector<double> RegionVolumes() const;
};

/// Labels the edge-connected components of `surface` (closed, manifold);
/// returns how many there are, in the order of their first triangle.
int LabelComponents(const SurfaceMesh& surface, std::vector<int>& componentOfTriangle);

/**
 * Depth (1 = outermost) and parent (-1 for none) of each of the
 * `numberOfComponents` disjoint closed components `componentOfTriangle`
 * gives, by winding numbers; orientation independent, each component only
 * needs to be consistently oriented in itself.
 */
void NestComponents(const SurfaceMesh& surface, const std::vector<int>& componentOfTriangle,
  int numberOfComponents, std::vector<int>& depth, std::vector<int>& parent);

/**
 * Components, nesting, regions and inner points of a surface that passed
 * CheckAndRepairSurface (closed, manifold, free of self-intersections,
 * each component consistently oriented).
 */
SurfaceNesting AnalyseNesting(const SurfaceMesh& surface);

} // namespace odt

#endif
