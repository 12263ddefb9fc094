// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSurfaceRemesher.h
 * @brief Algorithm 1 step 1: remeshes the boundary surface into near-
 *        equilateral triangles whose size follows a surface density, with
 *        sharp features kept exactly.
 *
 * The volume mesher keeps the boundary triangles fixed, so its output is never
 * better than its boundary. This stage replaces a raw surface (CAD or scan
 * STL: long thin triangles, uneven sizes, sharp edges) by one of the same
 * shape whose vertices follow the surface density ρ_s and whose triangles are
 * close to equilateral.
 *
 * Method: adaptive isotropic remeshing (Botsch & Kobbelt 2004, with the
 * sizing of Dunyach et al. 2013) whose relaxation step is a Lloyd iteration of
 * the density-weighted centroidal Voronoi tessellation restricted to the
 * surface, approximated on the mesh's own barycentric dual cells. The target
 * edge length is L(x) = c·ρ_s(x)^(-1/4) (a 2D CVT equidistributes ρ_s·h⁴),
 * with c set from the requested number of vertices and corrected as the
 * count converges. Each iteration
 *   1. splits edges longer than 4/3·L (red-green subdivision, batched),
 *   2. collapses edges shorter than 4/5·L (independent set, link condition,
 *      no normal flip, no edge longer than 4/3·L created),
 *   3. flips edges to the intrinsic Delaunay triangulation where the two
 *      triangles are nearly coplanar (maximises the minimum angle),
 *   4. moves every vertex to the ρ_s-weighted centroid of its dual cell in
 *      its tangent plane (the RCVT's Lloyd step; gradient 2·m_i·(s_i − c_i))
 *      and projects it back onto the input surface.
 * We chose this over computing the restricted Voronoi diagram exactly
 * (clipping every Voronoi cell by every input triangle, as geogram does) and
 * taking its dual: the dual of an RVD is a manifold surface only when the
 * sampling is dense enough relative to the local feature size, and
 * feature preservation needs extra machinery on top. Every local operation
 * here is checked (link condition, orientation), so the output is closed,
 * manifold and consistently oriented by construction, at any density.
 *
 * Sharp features: an input edge is a feature when the angle between the
 * normals of its two triangles exceeds `featureAngle` (VTK's convention, as
 * in vtkFeatureEdges). Feature edges form curves; their endpoints, branch
 * points and points where a curve turns by more than `featureAngle` are
 * corners, which are never moved or removed. Feature vertices move only along
 * their curve (1D density-weighted Lloyd) and are projected onto it; all other
 * vertices stay on the faces ("patches") between feature curves and are
 * projected onto their own patch only, so no triangle is ever folded over a
 * sharp edge. A cube's 12 edges and 8 corners come out exactly. Feature
 * chains that end without meeting another feature, feature networks
 * shorter in all than two target edge lengths, and the rings of patches
 * smaller than 0.01·L² (merged into the neighbour they share the longest
 * border with) are dropped as noise (a 60° test finds many on scanned
 * surfaces; a CAD part's sharp edges form closed networks). Where a scan
 * crumples below the size (feature edges and corners crowd within L), the
 * spot is cut out and filled by a fan over its rim before remeshing
 * (filledNoiseSpots). When the remesh with the spots filled fails its
 * check, it is run again with the small patches merged only, then with the
 * input's features as they are (odtReferenceSurface.h, NoiseTreatment).
 *
 * The input's features and the projections onto it are odtReferenceSurface.h;
 * the triangle angle statistics are odtQuality.h's, the ρ^(4/5) surface
 * density odtDensity.h's (PowerDensity).
 *
 * Known limits: vertices lie on the *input* polyhedron, so a coarse input of a
 * curved shape stays as faceted as it was (only finer); features with a normal
 * angle below `featureAngle` are smoothed over; feature curves closer together
 * than the target edge length cannot be separated and the triangles between
 * them stay thin; where the input folds back closer than the edge length (scan
 * crevices, slits) the output bridges the fold with longer triangles after the
 * repair (odtSurfaceRepair.h), whose thin triangles a checked tidy-up raises
 * where it can; on a scan whose 60° feature test finds crumpled ridges the
 * corners, closer together than the edge length, pin triangles far smaller
 * than it (the femur at 1000 points: 131 corners on 243 feature edges; 172 of
 * the 228 edges shorter than a quarter of the size join two corners); the
 * tidy-up merges such corners where its checked operations allow (edges
 * below half the size, MergeablePin in odtSurfaceRepair.h), but pins farther
 * apart stay, against which the volume mesh keeps flat tets where the
 * crowded-spot fill does not apply or is undone (the femur at 500 points,
 * where a spot below the crowding thresholds leaves a folded knife edge and
 * 4 tets below 15°; FeatureAngle 180 drops the corners, but then the repair
 * does not always finish); the fill moves the surface by up to about 1.5 L
 * where it replaces a spot (a fan, not a smooth patch); defects the repair cannot remove (a degenerate triangle
 * between feature vertices) are refined locally up to three halvings of the
 * size, after which the output check fails with a message.
 */
#ifndef odtSurfaceRemesher_h
#define odtSurfaceRemesher_h

#include "odtDensity.h"
#include "odtParameters.h"
#include "odtQuality.h"
#include "odtReferenceSurface.h"
#include "odtRepairSurface.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include <string>
#include <vector>

namespace odt
{

struct SurfaceRemeshParameters
{
  /// Target number of output vertices (≥ 4); used when targetEdgeLength <= 0.
  int numberOfPoints = 2000;
  /// Target edge length where ρ_s is largest, in the coordinates of the
  /// surface; 0 (default) derives it from numberOfPoints.
  double targetEdgeLength = 0.0;
  /// Feature edges: normal angle above this, in degrees (0..180; 60).
  double featureAngle = 60.0;
  /// Split / collapse / flip / relax iterations (≥ 1; 10).
  int iterations = 10;
  /// Lloyd relaxation sweeps per iteration (≥ 1; 5).
  int relaxationSteps = 5;
  /// Pipeline (the VTK layer's density grid): ρ_s is raised to at least
  /// densityFloor × max ρ_s. Default DefaultDensityFloor, range [1e-12, 1].
  double densityFloor = DefaultDensityFloor;
  /// Memory limit in MB: a remeshing whose estimated peak (odtMemory.h) is
  /// larger is refused before anything is allocated. 0 (default) = the
  /// memory available. Range [0, ∞).
  double maximumMemory = 0.0;
  /// The VTK filter's repair of a broken input before it remeshes
  /// (odtRepairSurface.h; RemeshSurface itself takes a valid surface and
  /// ignores it). Default Auto, tolerance 1e-3.
  SurfaceRepairParameters surfaceRepair;

  /// Empty when valid, otherwise what is wrong.
  std::string check() const;
};

/// The user-visible parameters of SurfaceRemeshParameters (odtParameters.h).
const ParameterTable<SurfaceRemeshParameters>& SurfaceRemeshParameterTable();

struct SurfaceRemeshResult
{
  /// Empty on success; otherwise why there is no surface (surface is empty).
  std::string error;
  bool aborted = false;
  SurfaceMesh surface;
  std::vector<SurfaceVertexKind> kinds; ///< per output vertex
  /// Per output vertex: the input vertex it is (corners), or -1.
  std::vector<int> sourceVertex;
  /// Per output triangle: the patch (a face between feature curves, numbered
  /// from 0 in the order found on the input) it lies on; boundary tags.
  std::vector<int> trianglePatch;
  int featureEdges = 0;  ///< input feature edges found
  int featureCurves = 0; ///< curves they form
  int corners = 0;
  int iterations = 0;
  /// Times the output intersected itself and was refined around the
  /// intersections (at most 3; see RemeshSurface).
  int refinements = 0;
  /// Vertices merged away to remove self-intersections and degenerate
  /// triangles (odtSurfaceRepair.h), over all attempts.
  int repairCollapses = 0;
  /// Flips, collapses and moves that raised the smallest angles the repair
  /// left (TidyRepairedSurface), over all attempts.
  int tidyOperations = 0;
  /// Spots of the input where features crowd (a scan's noise below the
  /// edge length, odtReferenceSurface.h) that were cut out and filled by a
  /// fan over their rim before remeshing: how many rim loops (0 when none,
  /// or when that remesh failed its check and a weaker treatment was used).
  int filledNoiseSpots = 0;
  double targetEdgeLength = 0.0; ///< c, the edge length where ρ_s is largest
  TriangleAngleSummary before, after;
};

/**
 * Remeshes `input`, a closed, manifold, outward-oriented triangle surface (as
 * left by CheckAndRepairSurface), with density `density` (ρ_s, evaluated at
 * the surface's coordinates, which should be normalised as the rest of the
 * core's). The output is checked to be closed, manifold, oriented and free of
 * self-intersections. Its self-intersections and degenerate triangles are
 * first repaired by checked collapses and flips (odtSurfaceRepair.h). What
 * is left happens where the input has details
 * (a thin tunnel, two sheets closer than the edge length) that the target
 * size cannot resolve: the edge length is then halved around them and a few
 * more iterations run, up to three times. If the output still fails the
 * check, `error` says why and the surface is empty.
 */
SurfaceRemeshResult RemeshSurface(const SurfaceMesh& input, const DensityField& density,
  const SurfaceRemeshParameters& parameters, Visitor* visitor = nullptr);

} // namespace odt

#endif
