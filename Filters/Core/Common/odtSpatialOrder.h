// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSpatialOrder.h
 * @brief Morton (Z-order) ordering of points, for memory locality.
 *
 * Everything the core indexes by vertex (the mesh's points, tolerances, the
 * energy's gradient) is read tet by tet: with the vertices of a tet close in
 * memory, the relocation runs at cache speed. Random sampling order made it
 * 2.4 times slower per tet at 870,000 tets than at 46,000 (measured on the
 * cube). Points are also inserted in this order (short walks).
 */
#ifndef odtSpatialOrder_h
#define odtSpatialOrder_h

#include "odtTypes.h"

#include <vector>

namespace odt
{

/// The indices [begin, end) of `points` in Morton order of their bounding
/// box (ties in index order: deterministic).
std::vector<int> SpatialOrder(const std::vector<Vec3>& points, int begin, int end);

/// Reorders `points` in place into Morton order.
void SortSpatially(std::vector<Vec3>& points);

} // namespace odt

#endif
