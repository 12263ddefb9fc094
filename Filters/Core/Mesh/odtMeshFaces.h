// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMeshFaces.h
 * @brief The faces of a list of tetrahedra, each once with the one or two
 *        tetrahedra it bounds: where the domain boundary (faces of one tet),
 *        the region interfaces and the non-manifold spots of a given mesh
 *        are found.
 *
 * Faces are paired by sorting their vertex triples, O(T log T), with no
 * adjacency structure needed (odt::Tetrahedralization needs the constrained
 * faces before it can be built; this is how they are found). For the
 * boundary faces alone see ExtractBoundaryFaces (odtBoundaryFaces.h); this
 * adds the interior pairs and refuses faces of three tets.
 */
#ifndef odtMeshFaces_h
#define odtMeshFaces_h

#include "odtTypes.h"

#include <string>
#include <vector>

namespace odt
{

struct MeshFace
{
  /// The vertices of face `face` of `tet`, ordered so that the right-hand
  /// normal points out of `tet` when it is positive.
  Triangle vertices{};
  int tet = -1;
  int face = -1; ///< 0..3: the face opposite vertex `face` of `tet`
  /// The tetrahedron on the other side, or -1 on the domain boundary.
  int other = -1;
};

/**
 * Every face of `tets` once, in the order of their sorted vertex triples.
 * Returns false (with `error` naming the face's vertices) when a face is
 * shared by more than two tetrahedra.
 */
bool CollectFaces(const std::vector<Tetrahedron>& tets, std::vector<MeshFace>& faces, std::string& error);

} // namespace odt

#endif
