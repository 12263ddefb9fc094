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

#include "odtTypes.h"

#include <Eigen/Core>

#include <vector>

namespace odt
{

class BoundaryGuard
{
public:
  explicit BoundaryGuard(const SurfaceMesh& boundary);

  /// Parameter t in [0, 1] of the first crossing of the segment from → to
  /// with a boundary triangle; 1 when the segment crosses nothing (or ends
  /// exactly on the boundary, which callers avoid by stopping halfway).
  double FirstCrossing(const Vec3& from, const Vec3& to) const;

  /// Shortens in place the moves from `from` to `to` (packed xyz of the free
  /// points) that would cross the boundary. Returns how many were shortened.
  int Project(const Eigen::VectorXd& from, Eigen::VectorXd& to) const;

private:
  const SurfaceMesh& Boundary;
  Vec3 Origin;
  double CellSize;
  int Dims[3];
  std::vector<int> CellStart; ///< CSR offsets into CellTriangles
  std::vector<int> CellTriangles;

  int CellIndex(int i, int j, int k) const { return (k * this->Dims[1] + j) * this->Dims[0] + i; }
  void CellOf(const Vec3& p, int c[3]) const;
};

} // namespace odt

#endif
