// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtRepairSurface.h
 * @brief Turns any triangle surface or soup (open, non-manifold,
 *        self-intersecting, several crossing shells, inconsistently
 *        oriented) into the closed, manifold, oriented, non-self-intersecting
 *        boundary the mesher needs, within a stated distance of the input.
 *
 * Why this design:
 * - **Valid input skips everything.** With Mode::Auto the project's own
 *   check (CheckAndRepairSurface, odtSurfaceCheck.h) runs first on a copy;
 *   when it passes, the input is returned bit for bit and no repair step
 *   runs, so every mesh of a valid surface stays what it was with Off.
 * - **Local repair first.** Most broken surfaces are nearly right: a soup
 *   whose triangles share coordinates but not indices, patches whose
 *   vertices miss each other by a crack, some duplicate or zero-area
 *   triangles, flipped faces, a bow-tie vertex, a scan's holes. These are
 *   mended where they are, the input triangles kept as they are: vertices
 *   closer than the weld radius are merged (cracks), duplicate and
 *   degenerate triangles dropped, the soup oriented with non-manifold
 *   vertices and edges split (CGAL PMP orient_polygon_soup), borders
 *   stitched, and every hole filled with Liepa's triangulation refined and
 *   faired (triangulate_refine_and_fair_hole: a smooth cap, not a flat fan,
 *   where the hole is curved). The result must then pass the project's own
 *   check, which also orients every shell outward by its nesting depth.
 * - **Global fallback second.** What local repair cannot mend (triangles
 *   that cross, shells that interpenetrate, open sheets that are only a
 *   solid together) is rebuilt from outside by CGAL's 3D Alpha Wrapping
 *   (Portaneri et al. 2022): a surface at distance `offset` outside the
 *   input, carved by a ball of radius `alpha`, closed, 2-manifold and free
 *   of self-intersections by construction. Crossing shells become their
 *   union. It rounds sharp edges by the offset and bridges concavities
 *   narrower than alpha, so it is kept for what needs it. Mode::Wrap always
 *   wraps.
 * - **An open sheet is refused.** A surface that encloses no volume (a
 *   plane, a lone patch) gives a wrap that is only the offset band around
 *   the sheet; that, and a hole whose cap would be as large as the surface
 *   it closes (a patch, not a solid with a hole), is reported as an error.
 * - **CGAL stays behind a plain C++ interface** (odtCGALSurface.h, two
 *   translation units: the PMP repair and the wrap), as TetGen does behind
 *   odtTetGenCall.h: nothing here or above sees a CGAL type.
 *
 * Fidelity: SurfaceDistance is the largest distance from an input vertex
 * (and triangle centroid) that bounds the solid to the output, measured
 * with an AABB tree, relative to the bounding-box diagonal. Zero-area and
 * repeated-index triangles bound nothing and are not measured; an input
 * triangle kept as an output triangle is at distance 0. A point farther
 * than the tolerance from the output and inside the output solid does not
 * bound it (a vertex of a triangle that crosses into another shell of a
 * union, an inner shell, a fin) and is not counted; a triangle none of
 * whose points count is inside and reported in FacesDiscarded. Known limit:
 * the side test cannot tell such a point from the floor of a groove
 * narrower than alpha that the wrap bridged; neither is counted.
 */
#ifndef odtRepairSurface_h
#define odtRepairSurface_h

#include "odtParameters.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include <string>

namespace odt
{

/// Parameters of RepairSurface. Defaults and ranges in
/// SurfaceRepairParameterTable(), checked by check().
struct SurfaceRepairParameters
{
  enum class Mode
  {
    Off = 0,  ///< no repair: the caller's check refuses a broken surface
    Auto = 1, ///< valid input untouched; broken input repaired (local, else wrap)
    Wrap = 2  ///< always rebuild the boundary by alpha wrapping
  };
  /// Default Auto, range {Off, Auto, Wrap}.
  Mode mode = Mode::Auto;
  /// Largest distance allowed between the input and the repaired boundary,
  /// as a fraction of the bounding-box diagonal. Default 1e-3 (fTetWild's
  /// envelope), range (0, 0.1].
  double tolerance = 1e-3;
  /// The wrap's alpha (ball radius), as a fraction of the diagonal; details
  /// and concavities narrower than this are bridged. Default 0.01 (the
  /// measured cost on a 2-core machine: odtRepairSurface.cxx, WrapAlpha),
  /// range [1e-3, 0.5].
  double wrapAlpha = 0.01;

  /// Empty when usable, else the reason.
  std::string check() const;
};

/// The bounding-box diagonal of the finite points that valid triangles of
/// `soup` use (0 if none): the length that RepairSurface's tolerance and
/// wrap alpha are fractions of.
double UsedDiagonal(const SurfaceMesh& soup);

/// The user-visible parameters of SurfaceRepairParameters (odtParameters.h).
const ParameterTable<SurfaceRepairParameters>& SurfaceRepairParameterTable();

/// What RepairSurface did.
struct SurfaceRepairReport
{
  /// Empty on success; else why there is no surface (one sentence).
  std::string error;
  /// The run was aborted by the visitor (no surface, no error).
  bool aborted = false;
  /// Nothing was done: Off, or Auto on a valid surface (output = input).
  bool untouched = true;
  /// The boundary was rebuilt by alpha wrapping.
  bool wrapped = false;
  /// Why the wrap was needed (the local repair's failed check), or "".
  std::string wrapReason;
  /// The wrap's alpha, relative to the diagonal (0 unless wrapped): the
  /// parameter's, or larger when the wrap at it held no volume (holes
  /// wider than alpha; see RepairSurface).
  double wrapAlpha = 0.0;

  int holesFilled = 0;              ///< border loops closed by a faired cap
  int nonManifoldEdgesResolved = 0; ///< edges used by more than two triangles, gone
  int nonManifoldVerticesResolved = 0; ///< vertices whose triangles formed several fans, gone
  int intersectionsResolved = 0;    ///< pairs of crossing triangles, gone
  int facesReoriented = 0;          ///< kept input triangles whose orientation was reversed
  /// Input triangles not in the output: invalid, duplicate and zero-area
  /// ones (local repair), or those left inside the solid (wrap).
  int facesDiscarded = 0;
  int pointsMerged = 0; ///< input points merged into another (duplicates, cracks)
  /// Largest distance from the input that bounds the solid to the output,
  /// relative to the bounding-box diagonal (see the file comment).
  double surfaceDistance = 0.0;
  double seconds = 0.0;
  /// One line saying what was done ("" when untouched).
  std::string summary;
};

struct RepairedSurface
{
  SurfaceMesh surface;
  SurfaceRepairReport report;
};

/**
 * Repairs `soup` (any coordinates; triangles with invalid indices and
 * points that are not finite are dropped) as the file comment says. The
 * output is closed, manifold, oriented outward per shell and free of
 * self-intersections (CheckAndRepairSurface passes on it), or the report
 * has an error. `visitor` may be null; progress goes to it and it is polled
 * for abort. Never throws.
 */
RepairedSurface RepairSurface(
  const SurfaceMesh& soup, const SurfaceRepairParameters& parameters, Visitor* visitor = nullptr);

/// The report's summary plus its counts in one line, for warnings and the CLI.
std::string DescribeRepair(const SurfaceRepairReport& report);

} // namespace odt

#endif
