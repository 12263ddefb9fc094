// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSizingField.h
 * @brief Automatic sizing field from the local feature size of a closed
 *        surface (paper section 5.2, following Alliez et al. 2005).
 *
 * Method, in four stages:
 *
 * 1. **Dense surface sample** (SampleSurface): the surface vertices, points
 *    on every edge at spacing <= h and the interior points of a barycentric
 *    lattice of every triangle (n = the largest subdivision of its edges), so
 *    that no two samples are generated twice. The added samples are placed on
 *    the Phong tessellation (shape factor 1/2) of the triangles, with corner
 *    normals smoothed only across edges flatter than the crease angle, and
 *    samples on crease edges stay on the straight edge. Why: samples on the
 *    flat facets of a curved surface's tessellation resolve the facets'
 *    shallow creases, whose medial axis reaches the surface (the edge
 *    midpoints of a sphere's inscribed polyhedron lie on the sphere of
 *    diameter [centre, vertex], which halves the lfs at every vertex); on
 *    the Phong surface they lie near the smooth surface instead. Normals
 *    (used only to tell the inner side from the outer) are the outward
 *    triangle normals, area-weighted at shared vertices and edges.
 * 2. **Poles** (EstimateLocalFeatureSize): the Delaunay tetrahedralisation of
 *    the samples (TetGen 1.5, plain Delaunay: switches -QJ, no PLC) gives the
 *    Voronoi vertices as the tets' circumcentres, computed from determinants
 *    in coordinates normalised to the unit box. Only reliable circumcentres
 *    are used: tets whose circumradius exceeds twice their longest edge
 *    (slivers of nearby samples, whose circumcentre moves by δ·(R/ℓ)² when a
 *    sample moves by δ: on a sphere such poles scatter by 9% of R) and
 *    numerically flat tets are skipped. For each sample s with
 *    outward normal n, the inner pole is the farthest circumcentre c of its
 *    incident tets with (c - s)·n < 0 and the outer pole the farthest with
 *    (c - s)·n > 0 (Amenta-Bern, with the known normal choosing the side).
 *    Samples on the convex hull of the sample set have an unbounded Voronoi
 *    cell (outer pole at infinity): 8 dummy points far away (the corners of
 *    4 times the unit box) bound the diagram, so these outer poles are far
 *    from the surface and never the nearest pole of a sample closer to the
 *    surface than the medial axis; the dummies' own poles are not used.
 * 3. **Local feature size**: the poles approximate the medial axis, so
 *    lfs(s) is estimated as the distance from s to the nearest pole of all
 *    samples (a kd-tree search).
 * 4. **Sizing with bounded gradation** (ComputeSizingGrid): on a uniform grid,
 *    μ(x) = min over the samples y of (lfs(y)/featureScale + gradation·|x − y|),
 *    clamped to [minimumSize, maximumSize]. Computed by vector propagation
 *    (a Dijkstra-ordered distance transform over the 26 neighbours of every
 *    node, each node keeping its best source sample), in O(N log N) for N
 *    grid nodes instead of the O(N × samples) brute force.
 *
 * Guarantees: every grid value is exactly f_y(x) = lfs(y)/featureScale +
 * gradation·|x − y| for some sample y (before clamping), so μ is never below
 * the true minimum over the samples; it is exactly gradation-Lipschitz between
 * any two 26-neighbours of the grid (proof at ComputeSizingGrid). Vector
 * propagation may keep a source that is not the global optimum at a few nodes
 * (the classical error of vector distance transforms; measured against brute
 * force, see below).
 *
 * Known limits:
 * - Sharp convex edges and corners: the medial axis reaches them, so the true
 *   lfs goes to 0 there; the estimate goes to about the sample spacing (the
 *   samples do not resolve closer medial-axis points). The minimumSize clamp
 *   bounds the refinement. The shallow edges of a curved surface's
 *   tessellation (flatter than the crease angle, 45°) are smoothed by the
 *   Phong placement instead; the Phong surface is only C0 across triangle
 *   edges, so a very coarse tessellation can still lower the estimate.
 * - Poles come only from tets with circumradius <= 2 × longest edge: a part
 *   of the medial axis reached only through such slivers would be missed
 *   (not observed on the test shapes, where tets spanning the domain reach it).
 * - Accuracy (Testing/Core/TestSizingField): on a sphere tessellated with
 *   5120 triangles, sampled at 0.05 R, the estimate is within 0.2% of R at
 *   every sample (also at 0.02 R); on a 2 x 2 x 0.2 slab sampled at 0.025,
 *   within 1% of t/2 on the big faces away from the rim.
 * - The vector propagation can keep a non-optimal source where additively
 *   weighted regions are thin: measured at most 3.4% above the exact
 *   minimum over the samples at Gradation 0.4 (10% at 1.3).
 * - Noise: bumps of the size of the sample spacing create medial-axis
 *   branches (poles close to the surface) and lower the estimate locally;
 *   the optional medial-ball angle filter (minimumPoleAngle) removes the
 *   shallow ones, but also the lfs of blunt convex edges, on purpose.
 * - With the angle filter on, every pole must come from a tet spanning at
 *   least that angle: on a sphere the tet holding the centre spans at least
 *   109.5° (the regular tet's angle), so filters above that can lose the
 *   centre and overestimate the lfs of round parts.
 * - The sample must be dense relative to the features (the Amenta-Bern
 *   guarantees need an ε-sample, ε < 0.4): features thinner than about the
 *   sample spacing are resolved only down to it.
 * - Lengths are in the caller's units; only the Delaunay step works in
 *   normalised coordinates internally.
 * - Single-threaded and deterministic. The TetGen call cannot be
 *   interrupted: the progress callback is polled between stages and during
 *   the propagation.
 * - The surface must be closed and oriented outward (odt::CheckAndRepairSurface).
 */
#ifndef odtSizingField_h
#define odtSizingField_h

#include "odtParameters.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace odt
{

/// Parameters of the sizing field. Lengths are in the surface's units.
struct SizingFieldParameters
{
  /// μ = lfs / featureScale near the surface: about 2·featureScale elements
  /// across a thin wall (lfs = half the thickness). Default 1, must be > 0.
  double featureScale = 1.0;
  /// Lipschitz constant of μ: how fast the size may grow away from small
  /// features (0.4: the size grows by 40% of the distance). Default 0.4,
  /// must be > 0.
  double gradation = 0.4;
  /// Lower clamp of μ; 0 = automatic: 1% of the bounding-box diagonal.
  /// Must be >= 0.
  double minimumSize = 0.0;
  /// Upper clamp of μ; 0 = automatic: 15% of the bounding-box diagonal
  /// (a ratio of 15 to the automatic minimum: 1/μ⁵ spans 1.3e-6..1, above
  /// the mesher's default density floor of 1e-6).
  /// Must be >= 0 and >= minimumSize when both are given.
  double maximumSize = 0.0;
  /// Spacing of the surface sample; 0 = automatic: the smallest spacing of
  /// the grid, widened when the sample would have more points than
  /// AutomaticSamplesPerNode × the grid's nodes (a thin slab's grid has a
  /// tiny spacing across it: its smallest spacing asked for 5 million
  /// samples, 60 s and 2.8 GB on a 64³ grid). Must be >= 0.
  double sampleSpacing = 0.0;
  /// Edges whose two triangles' normals differ by more than this (degrees)
  /// are creases: the sample stays on the flat triangles there. Default 45,
  /// in [0, 180].
  double creaseAngle = 45.0;
  /// Pole filter by medial-ball angle (degrees, 0 = off, the default): a
  /// Voronoi vertex is used as a pole only if the samples on its ball (the
  /// vertices of its Delaunay tet) subtend at least this angle at its
  /// centre, measured between their normals (robust for balls as small as
  /// the sample spacing). A convex edge of interior dihedral angle φ has medial balls
  /// whose touching points subtend 180° − φ; a thin wall gives about 180°.
  /// 100 ignores the medial-axis branches of edges blunter than 80° (a box's
  /// 90° edges are then not refined) and keeps thin walls and sharp wedges.
  /// In [0, 180).
  double minimumPoleAngle = 0.0;
  /// The automatic surface sample spacing (sampleSpacing 0) is widened until
  /// the sample has at most this many points per grid node (and at least
  /// MinimumAutomaticSamples): the field lives on the grid, which cannot use
  /// a sample much denser than itself, and the sample's Delaunay stage then
  /// costs about what the grid's propagation does. Every Data/ shape at 64³
  /// and 128³ (README) has fewer samples than that.
  static constexpr double AutomaticSamplesPerNode = 2.0;
  static constexpr double MinimumAutomaticSamples = 10000.0;
  /// Refuse samples beyond this count (memory and TetGen time guard).
  /// Default 5,000,000, must be >= 4.
  std::size_t maximumSamples = 5000000;

  /// The grid (see SizingGrid): points per axis when gridSpacing is 0.
  /// Default 64, range [2, 1024].
  int dimensions = 64;
  /// The grid spacing along every axis; 0 (default) uses `dimensions`.
  /// Range [0, ∞).
  double gridSpacing = 0.0;
  /// Margin added to the bounding box on each side, as a fraction of its
  /// largest extent. Default 0.05, range [0, 1].
  double margin = 0.05;
  /// Memory limit in MB: a field whose estimated peak (odtMemory.h: the
  /// samples and the grid) is larger is refused before anything is
  /// allocated. 0 (default) = the memory available. Range [0, ∞).
  double maximumMemory = 0.0;

  /// Empty when the parameters are valid, else a one-line reason.
  std::string check() const;
};



/// The dense surface sample and its local feature size.
struct SurfaceSamples
{
  std::vector<Vec3> points;
  std::vector<Vec3> normals; ///< unit, outward
  std::vector<double> lfs;   ///< estimated local feature size (after EstimateLocalFeatureSize)
  std::vector<Vec3> poles;   ///< all inner and outer poles found
  int numberOfVertices = 0;  ///< the first samples are the surface vertices
  int tetrahedra = 0;        ///< tets of the Delaunay tetrahedralisation
};

/// A uniform grid: point (i, j, k) is origin + (i, j, k) ⊙ spacing, index
/// i + nx·(j + ny·k) (VTK's order).
struct UniformGrid
{
  std::array<int, 3> dimensions = { 0, 0, 0 };
  Vec3 origin = Vec3::Zero();
  Vec3 spacing = Vec3::Ones();

  std::size_t size() const
  {
    return static_cast<std::size_t>(dimensions[0]) * dimensions[1] * dimensions[2];
  }
  Vec3 point(int i, int j, int k) const
  {
    return origin + Vec3(i * spacing[0], j * spacing[1], k * spacing[2]);
  }
};

/// The user-visible parameters of SizingFieldParameters (odtParameters.h).
const ParameterTable<SizingFieldParameters>& SizingFieldParameterTable();

/// Grids above this many points are refused (memory: about 50 bytes a point).
constexpr double MaximumSizingGridPoints = 5e7;

/**
 * The sizing grid over `bounds` (xmin, xmax, ymin, ...) grown by margin ×
 * the largest extent: `dimensions[a]` points along axis a, or, when
 * parameters.gridSpacing > 0, that spacing along every axis, centred.
 * Callers check its size against MaximumSizingGridPoints.
 */
UniformGrid SizingGrid(const double bounds[6], const SizingFieldParameters& parameters, const int dimensions[3]);

/// Wall-clock seconds of each stage.
struct SizingTimings
{
  double sampling = 0, delaunay = 0, poles = 0, lfsSearch = 0, propagation = 0;
  double total() const { return sampling + delaunay + poles + lfsSearch + propagation; }
};

struct SizingFieldResult
{
  std::string error; ///< empty on success
  bool aborted = false;
  SurfaceSamples samples;
  std::vector<double> sizing; ///< μ at every grid node, clamped
  /// lfs of the sample whose f_y gives μ at the node (before clamping):
  /// the feature size that controls the node.
  std::vector<double> lfs;
  double minimumSize = 0, maximumSize = 0, sampleSpacing = 0; ///< the values used (automatic ones resolved)
  SizingTimings timings;
};

/// Stage 1: dense sample of a closed, outward-oriented surface at spacing h > 0;
/// creaseAngle in radians.
SurfaceSamples SampleSurface(const SurfaceMesh& surface, double spacing, double creaseAngle = 0.7853981633974483);

/**
 * Stages 2 and 3: poles and lfs of every sample (fills samples.lfs, poles,
 * tetrahedra). Returns an error message, empty on success.
 * When not null, `timings` receives the delaunay, poles and lfsSearch times.
 * minimumPoleAngle in degrees (see SizingFieldParameters). `keepGoing` is
 * polled while TetGen runs (about ten times a second): false stops it and
 * the call returns an error.
 */
std::string EstimateLocalFeatureSize(SurfaceSamples& samples, SizingTimings* timings = nullptr,
  double minimumPoleAngle = 0.0, const std::function<bool()>& keepGoing = {});

/**
 * Stage 4: μ on `grid` from the samples' lfs, clamped to [minimumSize,
 * maximumSize] (both > 0, already resolved). Fills sizing and lfs (per node).
 * Returns false when aborted through `visitor` (may be null; it also gets
 * the progress).
 */
bool ComputeSizingGrid(const SurfaceSamples& samples, const UniformGrid& grid, double featureScale,
  double gradation, double minimumSize, double maximumSize, std::vector<double>& sizing,
  std::vector<double>& nodeLfs, Visitor* visitor = nullptr);

/// The whole pipeline: sample, poles, lfs, sizing grid.
SizingFieldResult ComputeSizingField(const SurfaceMesh& surface, const UniformGrid& grid,
  const SizingFieldParameters& parameters, Visitor* visitor = nullptr);

/// One plain Delaunay tetrahedralisation of `points` by TetGen (-QJ), for
/// benchmarks: the peer cost of the Delaunay stage. Returns the number of
/// tets, or -1 on failure.
long DelaunayTetrahedraCount(const std::vector<Vec3>& points);

} // namespace odt

#endif
