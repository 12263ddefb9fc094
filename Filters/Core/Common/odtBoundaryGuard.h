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
 * Crossings are found with a uniform grid of the boundary triangles (cells of
 * about the mean boundary edge length) and a segment-triangle test.
 */
#ifndef odtBoundaryGuard_h
#define odtBoundaryGuard_h

#include "odtTriangleGrid.h"
#include "odtTypes.h"

#include <Eigen/Core>

namespace odt
{

class BoundaryGuard
{
public:
  /// `relativeMargin`: the clearance kept from the boundary, as a fraction
  /// of the mean boundary edge length.
  explicit BoundaryGuard(const SurfaceMesh& boundary, double relativeMargin = DefaultRelativeMargin);

  /// Free vertices are kept 1% of a boundary edge away from the boundary.
  static constexpr double DefaultRelativeMargin = 1e-2;

  /// Distance from p to the boundary, or `within` if it is larger.
  double DistanceToBoundary(const Vec3& p, double within) const;

  /// The clearance kept from the boundary (absolute).
  double GetMargin() const { return this->Margin; }

  /// Parameter t in [0, 1] of the first crossing of the segment from → to
  /// with a boundary triangle; 1 when the segment crosses nothing (or ends
  /// exactly on the boundary, which callers avoid by stopping halfway).
  double FirstCrossing(const Vec3& from, const Vec3& to) const;

  /// Shortens in place the moves from `from` to `to` (packed xyz of the free
  /// points) that would cross the boundary. Returns how many were shortened.
  int Project(const Eigen::VectorXd& from, Eigen::VectorXd& to) const;

private:
  SurfaceMesh Boundary;
  double Margin;
  TriangleGrid Grid;

  /// Calls f(triangle) for every triangle registered in a grid cell that
  /// overlaps the box [lo, hi] (a triangle may be seen more than once).
  template <typename F>
  void ForEachTriangleNear(const Vec3& lo, const Vec3& hi, F&& f) const
  {
    this->Grid.ForEachInBox(lo, hi, [&](int t) { f(this->Boundary.triangles[t]); });
  }
  Vec3 ProjectMove(const Vec3& from, const Vec3& to) const;
};

} // namespace odt

#endif
