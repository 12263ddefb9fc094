// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtBoundarySliding.h
 * @brief Which boundary vertices may slide without changing the domain:
 *        those inside a flat patch, and those on a straight feature line.
 *
 * Read from the mesh's own boundary faces (the faces of one tetrahedron):
 * the unit normals of the faces around a boundary vertex are grouped into
 * planes (two faces are coplanar when their normals differ by less than
 * `SlidingPlaneTolerance`, in sine). One plane: the vertex is inside a flat
 * patch and may move in that plane. Two planes, and exactly two boundary
 * edges of the vertex where they meet, pointing in opposite directions
 * along the planes' common line: the vertex is on a straight piece of a
 * feature curve and may move along it. Anything else (corners, curved
 * surfaces, bends of a feature curve) is fixed. A move that keeps every
 * tetrahedron of the vertex's star positive then keeps its boundary faces
 * inside the same planes without folding, so the boundary's geometry is
 * unchanged (its triangles are not: they follow the vertex).
 */
#ifndef odtBoundarySliding_h
#define odtBoundarySliding_h

#include "odtTetrahedralization.h"
#include "odtVertexSmoothing.h"

#include <vector>

namespace odt
{

/// Normals whose cross product is below this are one plane: far above the
/// rounding of a flat patch's normals (~1e-15), far below any real crease.
constexpr double SlidingPlaneTolerance = 1e-9;

/// One constraint per boundary vertex (the vertices below
/// `numberOfBoundaryPoints`).
std::vector<MotionConstraint> ClassifyBoundaryVertices(const Tetrahedralization& mesh, int numberOfBoundaryPoints);

} // namespace odt

#endif
