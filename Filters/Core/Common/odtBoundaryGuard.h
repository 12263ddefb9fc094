// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtBoundaryGuard.h
 * @brief Keeps moving free vertices inside the domain.
 *
 * Near a boundary that is coarser than the interior spacing, or where the
 * circumcentres of boundary tetrahedra lie outside the domain, the ODT
 * gradient pushes free vertices outward: the constrained minimiser lies on
 * the boundary. A trial position outside the domain cannot be triangulated
 * with the boundary fixed. Rather than rejecting the whole step (which stalls
 * every other vertex with it), the optimiser's trial points are projected:
 * each vertex whose move would cross a boundary triangle stops halfway to the
 * crossing. Moves that do not cross anything are left exactly as they are, so
 * for small steps the projection is the identity and the Armijo line search
 * still terminates.
 *
 * Moves that approach the boundary stop at a margin: each boundary triangle
 * keeps free vertices relativeMargin × the mean boundary edge away, or (with
 * limitByThickness) ThicknessFraction × the local thickness of the domain
 * behind it if that is less: the distance from the triangle's centroid
 * along its inward normal to the next boundary triangle. A vertex already
 * closer than the margin may not come closer still. Without the thickness
 * cap, a domain thinner than two margins (a 1 × 1 × 0.02 slab of 12
 * triangles, a box stretched 1e6 times) had every vertex within the margin
 * of both sides: no move was allowed in the thin direction and the
 * optimiser crawled. Where the domain is thicker than ten margins (every
 * Data/ shape) the margins are the uniform ones.
 *
 * Crossings are found with a uniform grid of the boundary triangles (cells of
 * about the mean boundary edge length) and a segment-triangle test.
 */
#ifndef odtBoundaryGuard_h
#define odtBoundaryGuard_h

#include "odtTriangleGrid.h"
#include "odtTypes.h"

#include <Eigen/Core>

#include <vector>

namespace odt
{

class ThreadPool;

class BoundaryGuard
{
public:
  /// `relativeMargin`: the clearance kept from the boundary, as a fraction
  /// of the mean boundary edge length; `limitByThickness`: cap each
  /// triangle's margin at ThicknessFraction × the thickness behind it
  /// (`boundary` must then be oriented outward).
  explicit BoundaryGuard(
    const SurfaceMesh& boundary, double relativeMargin = DefaultRelativeMargin, bool limitByThickness = false);

  /// Free vertices are kept 1% of a boundary edge away from the boundary.
  static constexpr double DefaultRelativeMargin = 1e-2;
  /// ... but at most 10% of the local thickness of the domain.
  static constexpr double ThicknessFraction = 0.1;

  /// The smallest margin a thin place gets (unit-box units): the
  /// triangulator's refusal distance (TetGenTriangulator::MinimumClearance).
  static constexpr double MinimumMarginFloor = 1e-8;

  /// Distance from p to the boundary, or `within` if it is larger.
  double DistanceToBoundary(const Vec3& p, double within) const;

  /// True when every point of `points` from index `first` on is at least
  /// `clearance` from the boundary (the triangulators' refusal test).
  bool AllClear(const std::vector<Vec3>& points, int first, double clearance) const;

  /// The largest clearance kept from the boundary (absolute).
  double GetMargin() const { return this->MaximumMargin; }

  /// Parameter t in [0, 1] of the first crossing of the segment from → to
  /// with a boundary triangle; 1 when the segment crosses nothing (or ends
  /// exactly on the boundary, which callers avoid by stopping halfway).
  double FirstCrossing(const Vec3& from, const Vec3& to) const;

  /// Shortens in place the moves from `from` to `to` (packed xyz of the free
  /// points) that would cross the boundary. Returns how many were shortened.
  /// `pool`: threads for the moves (none: this thread); the result does not
  /// depend on their number.
  int Project(const Eigen::VectorXd& from, Eigen::VectorXd& to, ThreadPool* pool = nullptr) const;

  /// Moves per chunk of Project's parallel loop.
  static constexpr int ProjectGrain = 512;

private:
  struct Plane
  {
    Vec3 normal;   ///< unit, or zero for a degenerate triangle
    double offset; ///< normal · (a point of the triangle)
  };
  /// A point this many MaximumMargins or more from a triangle's plane is
  /// treated as at least MaximumMargin from the triangle (the factor covers
  /// the rounding of the plane and of the dot product).
  static constexpr double PlaneSlack = 1.5;

  SurfaceMesh Boundary;
  std::vector<double> Margins; ///< per boundary triangle, absolute
  std::vector<Plane> Planes;   ///< per boundary triangle
  double MaximumMargin;
  TriangleGrid Grid;

  /// Calls f(triangle index) for every triangle registered in a grid cell
  /// that overlaps the box [lo, hi] (a triangle may be seen more than once).
  template <typename F>
  void ForEachTriangleNear(const Vec3& lo, const Vec3& hi, F&& f) const
  {
    this->Grid.ForEachInBox(lo, hi, f);
  }

  Vec3 ProjectMove(const Vec3& from, const Vec3& to) const;
  void LimitMarginsByThickness();
  /// min(1, min over the triangles T of distance(p, T) / margin(T)).
  double RelativeClearance(const Vec3& p) const;
};

} // namespace odt

#endif
