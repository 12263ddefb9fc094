// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtCGALSurface.h
 * @brief The plain C++ interface to the CGAL functions the surface repair
 *        uses (odtRepairSurface.h); no CGAL type crosses it.
 *
 * CGAL's headers are heavy (the alpha wrap's translation unit alone takes
 * minutes and gigabytes to compile), so they are included in two files
 * only: odtCGALRepair.cxx (Polygon Mesh Processing: soup orientation,
 * stitching, hole filling; the AABB-tree distance and side queries) and
 * odtCGALWrap.cxx (Alpha_wrap_3). Every function catches CGAL's exceptions
 * and reports them as an error string.
 */
#ifndef odtCGALSurface_h
#define odtCGALSurface_h

#include "odtTypes.h"

#include <functional>
#include <string>

namespace odt
{
namespace cgal
{

/// Polled inside long loops; returns false to stop (abort).
using KeepGoing = std::function<bool()>;

struct LocalRepairOutcome
{
  /// Empty on success (which does not mean the surface is valid: the
  /// caller checks); else why the local repair could not finish.
  std::string error;
  bool aborted = false;
  SurfaceMesh surface;
  int holesFilled = 0;
  /// Holes not filled because their cap would be as large as the surface
  /// around them (an open sheet, not a solid with a hole).
  int holesRefused = 0;
  int bordersStitched = 0;
  /// Vertices duplicated by orient_polygon_soup and duplicate_non_manifold_vertices.
  int verticesSplit = 0;
};

/**
 * Orients the triangle soup `soup` (indices valid, no repeated index, no
 * zero-area triangle, no duplicate triangle: the caller's clean-up), splitting
 * non-manifold vertices and edges, turns it into a mesh, stitches borders
 * that coincide, and fills every hole (triangulate_refine_and_fair_hole)
 * whose cap is smaller than the connected component it closes.
 */
LocalRepairOutcome RepairLocally(const SurfaceMesh& soup, const KeepGoing& keepGoing);

struct WrapOutcome
{
  std::string error;
  bool aborted = false;
  SurfaceMesh surface;
};

/// CGAL::alpha_wrap_3 of the triangle soup, `alpha` and `offset` absolute.
WrapOutcome Wrap(const SurfaceMesh& soup, double alpha, double offset, const KeepGoing& keepGoing);

struct DistanceOutcome
{
  std::string error;
  /// Largest distance (absolute) from the vertices and centroids of the
  /// input triangles that bound the solid to `output`.
  double maximum = 0.0;
  /// Input triangles inside the solid (not counted).
  int insideTriangles = 0;
};

/**
 * The distance from `input` to the closed surface `output`. Triangles with
 * a repeated index or an area at most `minimumArea` are skipped (they bound
 * nothing); one that is an output triangle is at distance 0. A point (vertex
 * or centroid) farther than `tolerance` from `output` and inside it does not
 * bound the solid and is not counted; a triangle none of whose points count
 * is inside (insideTriangles).
 */
DistanceOutcome MeasureDistance(
  const SurfaceMesh& input, const SurfaceMesh& output, double tolerance, double minimumArea);

} // namespace cgal
} // namespace odt

#endif
