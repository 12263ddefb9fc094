// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtQuality.h
 * @brief Shape measures of tetrahedra and a mesh summary; the angles of
 *        the triangles of a surface.
 *
 * Conventions (the paper's and the output arrays'):
 * - radius ratio 3·r/R (inradius r, circumradius R): 1 for the regular
 *   tetrahedron, 0 when degenerate. Computed as 108·V² / (A·‖N‖) with A the
 *   total face area and N = 12·V·(c − x0) the determinant form of the
 *   circumcentre, so no division by a near-zero volume happens.
 * - dihedral angles in degrees, at the six edges: the regular tetrahedron has
 *   acos(1/3) = 70.53°.
 */
#ifndef odtQuality_h
#define odtQuality_h

#include "odtTypes.h"

#include <vector>

namespace odt
{

struct TetQuality
{
  double volume = 0.0;
  double radiusRatio = 0.0;
  double minDihedral = 0.0;
  double maxDihedral = 0.0;
};

TetQuality ComputeTetQuality(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3);

struct QualitySummary
{
  int vertices = 0;
  int tets = 0;
  double meanRadiusRatio = 0.0;
  double minRadiusRatio = 0.0;
  double minDihedral = 0.0;
  double maxDihedral = 0.0;
  int slivers10 = 0; ///< tets with a dihedral angle below 10°
  int slivers20 = 0; ///< tets with a dihedral angle below 20°
  double totalVolume = 0.0;
  int nonPositive = 0; ///< tets with volume <= 0
  /// The bound `slivers` and `lockedSlivers` are counted against (degrees).
  double sliverBound = 15.0;
  int slivers = 0;       ///< tets with a dihedral angle below sliverBound
  int lockedSlivers = 0; ///< those of them whose 4 vertices are boundary points
};

/// Every tet's quality and their summary: what the output arrays and the
/// field data (and odtmesh's report) show, computed once.
struct MeshQuality
{
  std::vector<TetQuality> tets;
  QualitySummary summary;
};

/// The quality of every tet of `mesh` (in whatever units its points are:
/// volumes are in those units cubed) and the summary, with slivers counted
/// below `sliverBound` degrees.
MeshQuality MeasureQuality(const TetMesh& mesh, double sliverBound = 15.0);

/// MeasureQuality(mesh, sliverBound).summary.
QualitySummary SummarizeQuality(const TetMesh& mesh, double sliverBound = 15.0);

/// Triangle angle statistics, in degrees.
struct TriangleAngleSummary
{
  int triangles = 0;
  double minAngle = 0.0;
  double meanMinAngle = 0.0; ///< mean over triangles of their smallest angle
  double maxAngle = 0.0;
  int below30 = 0;           ///< triangles with an angle below 30°
};

/// The angles of the triangles of `surface`.
TriangleAngleSummary SummarizeTriangleAngles(const SurfaceMesh& surface);
/// The smallest angle of each triangle, in degrees.
std::vector<double> TriangleMinAngles(const SurfaceMesh& surface);

} // namespace odt

#endif
