// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtBoundaryFaces.h
 * @brief The boundary triangles of a tetrahedral mesh (faces of exactly one
 *        tetrahedron), each with the tetrahedron and face it belongs to.
 *
 * FEM formats attach boundary conditions either to boundary triangles
 * (Gmsh physical surfaces, Medit) or to (element, side) pairs (Abaqus
 * surfaces, Exodus side sets); a BoundaryFace gives both. The face numbering
 * is VTK's (vtkTetra::GetFaceArray): face k of tetrahedron (0, 1, 2, 3) is
 * TetFaces[k], ordered so that its normal (right-hand rule) points out of a
 * positively oriented tetrahedron. It is also Exodus II's side numbering
 * (side k + 1), so no table is needed there; Abaqus names the same faces
 * S2, S3, S4, S1 (see AbaqusFaceNumber).
 */
#ifndef odtBoundaryFaces_h
#define odtBoundaryFaces_h

#include "odtTypes.h"

#include <array>
#include <vector>

namespace odt
{

/// Local vertex indices of the four faces of a tetrahedron, outward for a
/// positive tetrahedron (VTK's and Exodus II's order).
constexpr std::array<std::array<int, 3>, 4> TetFaces = { { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 2, 1 } } };

/// Abaqus' number (S1..S4) of TetFaces[face] of a C3D4 element, whose node
/// order is VTK's: S1 = nodes 1-2-3, S2 = 1-4-2, S3 = 2-4-3, S4 = 3-4-1.
constexpr int AbaqusFaceNumber(int face)
{
  return face == 3 ? 1 : face + 2;
}

struct BoundaryFace
{
  int tet = -1;  ///< the tetrahedron (index into TetMesh::tets)
  int face = -1; ///< which of its faces, 0..3 (TetFaces)
  Triangle vertices = { -1, -1, -1 }; ///< mesh vertex ids, outward for a positive tetrahedron
};

/**
 * The faces used by exactly one tetrahedron of `tets`, sorted by (tet, face):
 * the same mesh always gives the same list. Faces used by more than two
 * tetrahedra (a broken mesh) are not boundary faces and are not returned.
 * O(n log n) in the number of tetrahedra.
 */
std::vector<BoundaryFace> ExtractBoundaryFaces(const std::vector<Tetrahedron>& tets);

/**
 * For each face of `faces`, the index of the triangle of `triangles` with the
 * same three vertices (in any order), or -1 when there is none: the input
 * triangle a boundary face of the mesh came from.
 */
std::vector<int> MatchTriangles(const std::vector<BoundaryFace>& faces, const std::vector<Triangle>& triangles);

} // namespace odt

#endif
