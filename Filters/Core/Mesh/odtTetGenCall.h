// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTetGenCall.h
 * @brief Private to the core: the one way the core calls TetGen.
 *
 * TetGen reports errors by terminatetetgen() (replaced in
 * odtTetGenTerminate.cxx so that it throws instead of double-freeing) and, in
 * Debian's build, by failed assert()s, which abort() the process. CallTetGen
 * turns both into an error message, so no TetGen failure ever takes the host
 * application down.
 */
#ifndef odtTetGenCall_h
#define odtTetGenCall_h

#include "odtTriangulator.h"
#include "odtTypes.h"

#include <string>
#include <vector>

class tetgenio;

namespace odt
{
namespace detail
{

/// tetrahedralize(switches, &in, &out); empty on success, otherwise why not.
std::string CallTetGen(const char* switches, tetgenio& in, tetgenio& out);

/// Sets the (0-based) point list of `in` to `points`.
void SetTetGenPoints(tetgenio& in, const std::vector<Vec3>& points);

/**
 * The one setup of the piecewise linear complex every constrained TetGen
 * call of the core uses: one facet per boundary triangle (0-based point
 * indices) and one hole point inside each cavity, whose region TetGen then
 * removes (without them a cavity is filled with tets like the material).
 */
void SetTetGenFacets(tetgenio& in, const std::vector<Triangle>& triangles, const std::vector<Vec3>& holes);

/**
 * TetGen run with `switches` on the PLC `plc` (any switches with p, e.g.
 * "pq1.414Q" for a quality mesh, as peers and tests make input meshes for
 * the mesh optimiser): `mesh` gets TetGen's points (the PLC's first, then
 * TetGen's) and its tets, positively oriented. Empty on success, else
 * TetGen's failure.
 */
std::string TetGenMesh(const char* switches, const SurfaceMesh& plc, TetMesh& mesh);

/**
 * TetGen's constrained Delaunay tetrahedralisation (-pYQ) of `points` with
 * the PLC `triangles`, through CallTetGen, with the checks every caller
 * needs: a dropped, renumbered or unused point (index >=
 * numberOfBoundaryPoints) gives PointRejected, a TetGen error Failed. Tets
 * are positively oriented. With `neighbours`, also TetGen's neighbour list
 * (switch n: entry 4t + f is the tet across the face opposite vertex f of
 * tet t, −1 on the boundary), permuted with the tets' vertices. `holes`:
 * one point inside each cavity (SetTetGenFacets). The clearance check of
 * TetGenTriangulator is the caller's.
 */
TriangulationResult TetGenConstrainedDelaunay(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
  int numberOfBoundaryPoints, std::vector<int>* neighbours, const std::vector<Vec3>& holes = {});

} // namespace detail
} // namespace odt

#endif
