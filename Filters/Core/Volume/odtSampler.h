// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSampler.h
 * @brief Initial interior points (Algorithm 1 step 2): random points inside
 *        the domain with probability density proportional to ρ.
 *
 * The domain is given by a tetrahedralisation of it (the constrained Delaunay
 * tetrahedralisation of the boundary alone). A candidate is drawn uniformly in
 * the domain (a tetrahedron with probability ∝ its volume, then a uniform
 * point in it) and kept with probability ρ(p)/ρ_max: rejection sampling,
 * exact for any density bounded by DensityField::UpperBound().
 *
 * **Clearance.** A candidate must keep from every face of its tetrahedron a
 * distance of at least relativeClearance × that face's height and at least
 * minimumClearance (unit-box units). Because the boundary triangles are faces
 * of the tetrahedralisation and never cross a tetrahedron, the distance from
 * a point of tetrahedron T to the boundary is at least its distance to ∂T:
 * the clearance from the boundary is guaranteed without a search, and it is
 * relative to the *local* thickness of the domain (the tetrahedra's heights),
 * not to a global edge length (a global margin made thin slabs and stretched
 * boxes reject every candidate: an endless loop). The candidate is drawn
 * directly in the shrunken simplex {λ_i ≥ λmin_i} of its tetrahedron (an
 * affine image of the uniform one), with the tetrahedron chosen ∝ its volume
 * times the shrunken simplex's share of it: uniform on the admissible set,
 * no geometric rejection, so the loop is bounded by the density rejections
 * alone (at most MaximumRejectionsPerPoint per point).
 *
 * The triangulator refuses free points closer than
 * TetGenTriangulator::MinimumClearance to the boundary; minimumClearance is
 * ten times that, so a sampled point is never refused for its clearance.
 * Tetrahedra too thin to hold a point with that clearance get no points;
 * when they make up more than half of the domain's volume, the domain is
 * thinner than the sampling can resolve and sampling fails with a message.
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
  /// Smallest barycentric coordinate of a sample in its tetrahedron, i.e.
  /// its distance to each face as a fraction of the face's height.
  /// Default 1e-3 (0.4% of each tet's height next to every face is left
  /// empty, 1.2% of the volume); range [0, 0.25).
  double relativeClearance = 1e-3;
  /// Smallest distance to any face of its tetrahedron, in unit-box units.
  /// Default 1e-7: ten times the triangulator's own refusal distance
  /// (TetGenTriangulator::MinimumClearance, 1e-8, TetGen's -T tolerance).
  /// Range >= 0.
  double minimumClearance = 1e-7;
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

/// Called every few thousand candidates with the fraction of points placed;
/// returning false stops the sampling.
using SamplerProgress = std::function<bool(double fraction)>;

/**
 * `count` points inside the tetrahedra `tets` of `points` (positively
 * oriented), with the clearance described above.
 */
SampleResult SampleInteriorPoints(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const DensityField& density, int count, Random& random, const SamplerParameters& parameters = {},
  const SamplerProgress& progress = {});

} // namespace odt

#endif
