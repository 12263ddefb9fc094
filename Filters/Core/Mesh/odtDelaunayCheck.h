// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtDelaunayCheck.h
 * @brief For tests and benchmarks: does a tetrahedral mesh of a domain
 *        agree with TetGen's constrained Delaunay tetrahedralisation of the
 *        same points?
 *
 * The criterion of odtIncrementalTriangulator.h. Both must be valid meshes of
 * the same domain (positive tets, the boundary faces exactly the input
 * triangles, the same volume, no Steiner points on either side). Then:
 *  - Identical: the same tets;
 *  - Ties: TetGen's output is constrained Delaunay (every unconstrained face
 *    locally Delaunay) and so is ours: the two differ only where points are
 *    co-spherical;
 *  - NoLessDelaunay: TetGen's output is not constrained Delaunay (planar
 *    boundary quads, curved or non-convex boundaries: a CDT with robustly
 *    positive tets need not exist, and TetGen leaves non-Delaunay faces
 *    behind), and ours has no face a flip could make Delaunay and no more
 *    non-Delaunay faces away from the boundary (at most 2 boundary vertices
 *    among the five points of the face's two tets) than TetGen's;
 *  - Different: anything else (`why` says what).
 */
#ifndef odtDelaunayCheck_h
#define odtDelaunayCheck_h

#include "odtTypes.h"

#include <string>
#include <vector>

namespace odt
{

enum class CDTAgreement
{
  Identical,
  Ties,
  NoLessDelaunay,
  Different
};

const char* ToString(CDTAgreement agreement);

/// `points`: boundary points first (numberOfBoundaryPoints of them, the
/// vertices of `boundary`), then the free points; `tets` on them.
CDTAgreement CompareWithTetGen(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const std::vector<Triangle>& boundary, int numberOfBoundaryPoints, std::string* why = nullptr);

/// The same against TetGen's tets computed by the caller (on the same
/// points, its Steiner points included in `points`).
CDTAgreement CompareTriangulations(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const std::vector<Tetrahedron>& tetgenTets, const std::vector<Triangle>& boundary, int numberOfBoundaryPoints,
  std::string* why = nullptr);

} // namespace odt

#endif
