// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSampler.h
 * @brief Initial interior points (Algorithm 1 step 2): random points inside
 *        the domain with probability density proportional to ρ.
 *
 * The domain is given by a tetrahedralisation of it (the constrained Delaunay
 * tetrahedralisation of the boundary alone). A candidate is drawn uniformly in
 * the domain (a tetrahedron with probability ∝ its volume, then a uniform
 * point in it, barycentric coordinates at least 1e-6) and kept with
 * probability ρ(p)/ρ_max: rejection sampling, exact for any density bounded
 * by DensityField::UpperBound().
 *
 * **Clearance, relative to the local thickness.** A candidate p drawn in
 * tetrahedron T must be at least
 *     max(minimumClearance, min(margin, thicknessFraction × h_min(T)))
 * from the boundary (`distance`, the boundary guard's), where h_min(T) is T's
 * smallest height. The boundary triangles are faces of the tetrahedralisation
 * and never cross a tetrahedron, so the distance from p to the boundary is at
 * least its distance to ∂T; the points of T farther than thicknessFraction ×
 * h_min(T) from ∂T (a share of at least (1 − 4·thicknessFraction)³ of T,
 * 22% at the default) are therefore always admissible: the loop ends. A
 * global margin alone (1% of the mean boundary edge) rejected every
 * candidate where the domain is thinner than two margins (a 12-triangle
 * 1 × 1 × 0.02 slab, a box stretched 1e6 times): an endless loop without
 * progress events. Where the domain is thick the global margin decides, as
 * before.
 *
 * The triangulator refuses free points closer than
 * TetGenTriangulator::MinimumClearance (1e-8) to the boundary; minimumClearance
 * is ten times that, so a sampled point is never refused for its clearance.
 * Tetrahedra whose inradius is below minimumClearance cannot hold a point:
 * they get none, and when they make up more than maximumThinFraction of the
 * domain's volume the domain is thinner than the sampling can resolve and
 * sampling fails with a message.
 */
#ifndef odtSampler_h
#define odtSampler_h

#include "odtDensity.h"
#include "odtRandom.h"
#include "odtTypes.h"

#include <functional>
#include <string>
#include <vector>

namespace odt
{

struct SamplerParameters
{
  /// Every sample is at least this far from the boundary (unit-box units).
  /// Default 1e-7: ten times TetGenTriangulator::MinimumClearance (TetGen's
  /// -T tolerance). Range >= 0.
  double minimumClearance = 1e-7;
  /// The clearance asked for where the domain is thick (absolute; the
  /// boundary guard's margin). Default 0. Range >= 0.
  double margin = 0.0;
  /// ... capped at this fraction of the smallest height of the candidate's
  /// tetrahedron. Default 0.1, range [0, 0.2] (0.25 would leave nothing of a
  /// regular tetrahedron).
  double thicknessFraction = 0.1;
  /// Density rejections allowed per point before the remaining points are
  /// accepted without rejection (a density whose upper bound is far above
  /// its values). Default 1000.
  int maximumRejectionsPerPoint = 1000;
  /// Fraction of the domain's volume that may be too thin to hold a point
  /// before sampling fails. Default 0.5, range [0, 1].
  double maximumThinFraction = 0.5;

  /// Empty when usable, else the reason.
  std::string check() const;
};

struct SampleResult
{
  std::vector<Vec3> points;
  std::string error;         ///< empty unless the domain is too thin (then no points)
  bool aborted = false;      ///< `progress` returned false: fewer points
  double thinFraction = 0.0; ///< volume share of tetrahedra too thin to hold a point
};

/// Distance from p to the boundary, or `within` if that is less (the
/// boundary guard's DistanceToBoundary).
using BoundaryDistance = std::function<double(const Vec3& p, double within)>;
/// Called every few thousand candidates with the fraction of points placed;
/// returning false stops the sampling.
using SamplerProgress = std::function<bool(double fraction)>;

/**
 * `count` points inside the tetrahedra `tets` of `points` (positively
 * oriented), with the clearance described above (none when `distance` is
 * empty). The samples come in Morton order (SortSpatially,
 * odtSpatialOrder.h).
 */
SampleResult SampleInteriorPoints(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const DensityField& density, int count, Random& random, const SamplerParameters& parameters = {},
  const BoundaryDistance& distance = {}, const SamplerProgress& progress = {});



} // namespace odt

#endif
