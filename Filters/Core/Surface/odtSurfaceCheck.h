// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSurfaceCheck.h
 * @brief Validation and orientation repair of the input boundary surface.
 *
 * The mesher fills the domain bounded by a triangle surface. TetGen's
 * constrained Delaunay tetrahedralisation needs that surface to be a valid
 * piecewise linear complex: closed, manifold and free of self-intersections,
 * otherwise it fails deep inside with an unhelpful message, or silently
 * meshes the wrong region. Our own checks (the meshed volume must equal the
 * enclosed volume, boundary faces must point outward) additionally need a
 * consistent, outward orientation. CheckAndRepairSurface() tests all of this
 * up front, in this order, and stops at the first fatal problem:
 *
 * 1. empty: no points or no triangles;
 * 2. non-finite coordinates (NaN or inf) in any point;
 * 3. invalid triangles: vertex index out of range or repeated in a triangle
 *    (points not used by any triangle are allowed and ignored);
 * 4. degenerate triangles: area <= 1e-14 * (bounding-box diagonal)^2;
 * 5. closed and edge-manifold: every undirected edge is used by exactly two
 *    triangles (counts of boundary edges, used once, and non-manifold edges,
 *    used more than twice, are reported);
 * 6. vertex-manifold: the triangles around each vertex form a single fan
 *    (two closed sheets touching at one point are rejected);
 * 7. orientable: each connected component can be oriented consistently
 *    (every edge used once in each direction);
 * 8. self-intersections: any two triangles meeting other than in their
 *    shared vertex or shared edge, including touching and coplanar overlap.
 *
 * When all checks pass, the orientation is repaired in place: the smaller
 * set of triangles of each component is re-oriented to agree with the rest,
 * then whole components are flipped so that every normal points out of the
 * domain, each component by its own nesting depth (odtSurfaceComponents.h):
 * a component enclosed by an odd number of others bounds a cavity and faces
 * inward (the inner sphere of a hollow ball), one enclosed by an even number
 * faces outward. Components that cross each other are self-intersections,
 * reported as such ("components i and j ... intersect each other"). The
 * surface is left untouched when a fatal problem is found.
 *
 * Known limits:
 * - Geometric predicates are floating point with Shewchuk's static error
 *   bounds; a sign that cannot be certified is treated as zero, so
 *   configurations within rounding error of touching or of coplanar are
 *   reported as intersecting rather than resolved exactly.
 * - Points with identical coordinates but different indices are not merged:
 *   triangles meeting there count as self-intersecting.
 * - The self-intersection search uses a uniform grid sized from the mean
 *   triangle extent; surfaces mixing very large and very small triangles
 *   (orders of magnitude) become slower, though they stay correct.
 */
#ifndef odtSurfaceCheck_h
#define odtSurfaceCheck_h

#include "odtTypes.h"

#include <array>
#include <string>
#include <vector>

namespace odt
{

/// Outcome of CheckAndRepairSurface(). Counts belonging to checks after the
/// first fatal one are not computed and stay 0.
struct SurfaceReport
{
  /// The surface (after the orientation repair done in place) can bound a volume mesh.
  bool ok = false;
  /// One human-readable line explaining the first fatal problem; empty when ok.
  std::string message;
  /// Repairs that were done, e.g. "re-oriented 3 triangles to make the orientation consistent".
  std::vector<std::string> warnings;

  int boundaryEdges = 0;       ///< edges used by a single triangle
  int nonManifoldEdges = 0;    ///< edges used by more than two triangles
  int nonManifoldVertices = 0; ///< vertices whose triangles form more than one fan
  int degenerateTriangles = 0; ///< triangles of (near-)zero area
  int selfIntersections = 0;   ///< pairs of triangles that intersect improperly
  /// The first (up to 1000) of those pairs, as triangle indices.
  std::vector<std::array<int, 2>> intersectingPairs;
  int components = 0;          ///< connected components (through shared edges)

  /// Triangles re-oriented to agree with the rest of their component.
  int reorientedTriangles = 0;
  /// Whole components (all of the surface for a simple solid) were flipped to face outward.
  bool flipped = false;
  /// Volume of the domain after the orientation repair (positive when ok).
  double enclosedVolume = 0.0;
};

/**
 * Validates `surface` as the boundary of a 3D domain (see the file comment
 * for the checks and their order) and, when it is valid, repairs its
 * orientation in place so that the normals face out of the domain.
 */
SurfaceReport CheckAndRepairSurface(SurfaceMesh& surface);

/// The defects local remeshing operations can create, all of them (the
/// check stops at the first kind it finds).
struct SurfaceDefects
{
  /// Triangles of near-zero area (the check's threshold, step 4).
  std::vector<int> degenerateTriangles;
  /// Pairs of triangles that intersect improperly (step 8), the first 1000.
  std::vector<std::array<int, 2>> intersectingPairs;
  int selfIntersections = 0; ///< all such pairs
};

/// Degenerate triangles and self-intersections of `surface`, found as
/// CheckAndRepairSurface finds them, whatever else is wrong with it (open
/// or non-manifold parts are not reported). Empty for an empty surface or
/// invalid indices.
SurfaceDefects FindSurfaceDefects(const SurfaceMesh& surface);

/// Whether the distinct triangles s and t (indices into `points`) meet other
/// than in the vertices or the edge they share: the self-intersection
/// check's test, for one pair.
bool TrianglesIntersectImproperly(const std::vector<Vec3>& points, const Triangle& s, const Triangle& t);

/**
 * Signed volume enclosed by a closed triangle surface (divergence theorem),
 * positive when the normals, (p1 - p0) x (p2 - p0), face outward. The
 * triangle indices must be valid.
 */
double SignedVolume(const SurfaceMesh& surface);

} // namespace odt

#endif
