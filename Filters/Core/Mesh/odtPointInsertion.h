// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtPointInsertion.h
 * @brief Point location and Bowyer–Watson insertion of a vertex into a
 *        constrained Delaunay odt::Tetrahedralization.
 *
 * Used by the incremental triangulator to build its mesh from the boundary's
 * CDT by inserting the free points itself (TetGen's CDT of all the points at
 * once needs about 430 bytes per tet at its peak, ours 130: a million tets
 * fit in half a gigabyte), and available to any stage that inserts points.
 *
 * Insertion of p: the tet containing p is found by a visibility walk; the
 * cavity is the set of tets whose circumsphere strictly contains p,
 * connected to it across unconstrained faces (never across a constrained
 * one); where a boundary face of the cavity does not see p (a non-convex
 * boundary can put a conflicting tet behind a constraint), the tet behind it
 * is taken out of the cavity, until every boundary face sees p robustly
 * (IsRobustlyPositive of the new tet). The cavity is replaced by the cone
 * from p over its boundary. In exact arithmetic and without the shrinking,
 * the result is the CDT of the vertices; the caller runs the flip repair
 * (odtDelaunayRepair.h) on the new tets' faces for the rest.
 */
#ifndef odtPointInsertion_h
#define odtPointInsertion_h

#include "odtTetrahedralization.h"

#include <vector>

namespace odt
{

/// Visibility walk from tet `start` to the tet whose closure contains p:
/// that tet, or NoTet when the walk leaves the domain through a boundary face
/// (p outside, or the walk went around a non-convex corner). `path` (if
/// given) receives the tets crossed.
int LocatePoint(const Tetrahedralization& mesh, const Vec3& p, int start, std::vector<int>* path = nullptr);

/// The tet whose closure contains p: the walk from `hint`, else (around a
/// non-convex corner, or outside) a look at every tet; NoTet when none does.
int ContainingTet(const Tetrahedralization& mesh, const Vec3& p, int hint);

enum class InsertionStatus
{
  Inserted,
  Outside,    ///< no tet contains the point
  Coincident, ///< the point is a vertex already
  Failed      ///< no valid cavity (p on a constrained face, or rounding)
};

/**
 * Inserts the isolated vertex v (its position mesh.GetPoint(v)) by
 * Bowyer–Watson. `hint`: a live tet to start the walk from (updated to one
 * of the new tets). `created` (if given) receives the new tets.
 */
InsertionStatus InsertVertex(Tetrahedralization& mesh, int v, int& hint, std::vector<int>* created = nullptr);

} // namespace odt

#endif
