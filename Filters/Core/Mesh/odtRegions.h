// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtRegions.h
 * @brief Which solid region each tetrahedron of a mesh belongs to.
 *
 * A domain may be several bodies, each with cavities, and bodies inside
 * cavities (odtSurfaceComponents.h). The regions of a mesh follow from its
 * connectivity alone: tets sharing a face that is not a boundary triangle are
 * in the same region, and each boundary triangle bounds exactly one tet,
 * whose region is the one the triangle bounds. Labelling by this flood fill
 * rather than by TetGen's region attributes (-A) works on any mesh the
 * optimiser and its post-processes produce, whichever Triangulator made it,
 * and costs one sort of the faces.
 */
#ifndef odtRegions_h
#define odtRegions_h

#include "odtTypes.h"

#include <vector>

namespace odt
{

/**
 * Region of every tet of `tets`: `regionOfTriangle[t]` is the region that
 * boundary triangle t bounds. Tets connected through faces that are not
 * boundary triangles share a region; a connected set of tets that touches
 * no boundary triangle (impossible in a mesh bounded by the triangles) gets
 * -1.
 */
std::vector<int> LabelRegions(const std::vector<Tetrahedron>& tets, const std::vector<Triangle>& boundaryTriangles,
  const std::vector<int>& regionOfTriangle);

} // namespace odt

#endif
