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
 * exact for any density bounded by DensityField::UpperBound(). Candidates are
 * kept slightly away from the boundary faces (barycentric coordinates at
 * least 1e-6) so no point starts on the constraint.
 */
#ifndef odtSampler_h
#define odtSampler_h

#include "odtDensity.h"
#include "odtRandom.h"
#include "odtTypes.h"

#include <functional>
#include <vector>

namespace odt
{

/**
 * `count` points inside the tetrahedra `tets` of `points`. Returns fewer
 * points only when `keepGoing` (called every few thousand candidates) returns
 * false, or when 1000·count candidates were rejected (a density whose upper
 * bound is far above its values: the remaining points are then accepted
 * without rejection). Candidates for which `admissible` (if given) is false
 * are always redrawn (the driver uses it to keep points off the boundary).
 * The samples come in Morton order (SortSpatially, odtSpatialOrder.h).
 */
std::vector<Vec3> SampleInteriorPoints(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const DensityField& density, int count, Random& random, const std::function<bool()>& keepGoing = {},
  const std::function<bool(const Vec3&)>& admissible = {});



} // namespace odt

#endif
