// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtVertexSmoothing.h
 * @brief Optimisation-based smoothing of one vertex: the position that
 *        maximises the worst quality of the tetrahedra around it.
 *
 * Not a Laplacian (which moves a vertex to its neighbours' centroid whatever
 * that does to the worst tetrahedron): the objective is F(x) = min over the
 * star's tetrahedra and their six dihedral angles of the weighted sine
 * (odtImproveQuality.h), a non-smooth function of the vertex position x. It
 * is maximised as in Freitag, Jones & Plassmann ("An efficient parallel
 * algorithm for mesh smoothing", 1995), the method Stellar uses:
 *  - the active set: the functions within `ActiveFraction` of the minimum;
 *  - the search direction d: the point of least norm in the convex hull of
 *    their gradients (the steepest ascent direction of the minimum; d = 0
 *    means x is a stationary point, where no direction raises every active
 *    function);
 *  - the step: where the linear models predict that an inactive function
 *    becomes the minimum (the active ones rise at least at rate |d|²),
 *    at most `MaxStepFraction` of the star's mean edge length, then halved
 *    until the minimum really rises.
 * Gradients are central differences over a step of 1e-6 of the mean edge
 * length (exact enough for a direction; the line search checks every step).
 *
 * A boundary vertex may slide: inside the plane of its flat boundary patch,
 * or along the line of its straight feature curve (MotionConstraint). The
 * gradients are projected, and so is every trial position, so the vertex
 * stays on the boundary's geometry up to rounding.
 */
#ifndef odtVertexSmoothing_h
#define odtVertexSmoothing_h

#include "odtImproveQuality.h"
#include "odtTypes.h"

#include <vector>

namespace odt
{

/// How a vertex may move while it is smoothed.
struct MotionConstraint
{
  enum Kind
  {
    Fixed,   ///< not at all
    Free,    ///< anywhere (an interior vertex)
    InPlane, ///< in the plane through `origin` with unit normal `axis`
    OnLine   ///< on the line through `origin` with unit direction `axis`
  };
  Kind kind = Free;
  Vec3 origin = Vec3::Zero();
  Vec3 axis = Vec3::Zero();

  /// The closest point of the allowed set to p.
  Vec3 Project(const Vec3& p) const;
  /// The component of a displacement that keeps to the allowed set.
  Vec3 ProjectDirection(const Vec3& d) const;
};

struct SmoothingResult
{
  bool improved = false; ///< the worst quality rose
  Vec3 position = Vec3::Zero();
  double before = 0.0; ///< the star's worst quality at the start
  double worst = 0.0;  ///< and at `position`
  int iterations = 0;
};

/// Fraction of |worst quality| within which a function counts as active
/// (Stellar's active-set factor, 1.03).
constexpr double SmoothingActiveFraction = 0.03;
/// Largest step, as a fraction of the star's mean edge length.
constexpr double SmoothingMaxStepFraction = 0.3;

/**
 * Smooths vertex `v` of the tetrahedra `star` (all of which contain it),
 * the other vertices fixed, for at most `maxIterations` steps.
 */
SmoothingResult SmoothVertex(const std::vector<Vec3>& points, int v, const std::vector<Tetrahedron>& star,
  const QualityMeasure& measure, const MotionConstraint& constraint = {}, int maxIterations = 20);

/// The point of least norm in the convex hull of `vectors` (at most 16 are
/// used: the first ones). Exact enumeration of the faces of the hull's
/// simplices of up to three vectors; zero when the origin is inside.
Vec3 MinimumNormPoint(const std::vector<Vec3>& vectors);

} // namespace odt

#endif
