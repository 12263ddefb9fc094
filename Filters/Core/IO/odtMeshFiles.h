// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMeshFiles.h
 * @brief Readers of the tetrahedral meshes other generators write: Gmsh's
 *        .msh (ASCII, formats 2.2 and 4.1) and Medit's .mesh (ASCII), for
 *        `odtmesh --optimize`; and of OFF surfaces (.off), which VTK does
 *        not read, and OBJ surfaces (.obj), which VTK's reader refuses
 *        for statements it does not know.
 *
 * Only what the mesh optimiser needs is read: the nodes, the 4-node
 * tetrahedra and a region per tetrahedron; every other element (points,
 * lines, triangles, other volumes) is skipped and counted. Regions:
 *  - Gmsh 2.2: the element's first tag, its physical group (the second,
 *    its elementary entity, when it has no physical tag, i.e. 0);
 *  - Gmsh 4.1: the first physical group of the element's volume entity
 *    ($Entities), or the entity's tag when it has none;
 *  - Medit: the tetrahedron's reference.
 * Node numbers may be sparse (Gmsh) or 1-based (Medit); the result is
 * 0-based and dense, in the file's node order. Binary files are refused
 * with a message saying how to write ASCII.
 */
#ifndef odtMeshFiles_h
#define odtMeshFiles_h

#include "odtTypes.h"

#include <string>
#include <vector>

namespace odt
{

struct MeshFile
{
  std::vector<Vec3> points;
  std::vector<Tetrahedron> tets;
  std::vector<int> regions; ///< one per tet
  /// Elements that are not 4-node tetrahedra, skipped.
  long skippedElements = 0;
};

/// Reads a Gmsh .msh file (ASCII 2.2 or 4.1). Empty on success, else why
/// not (one sentence).
std::string ReadGmsh(const std::string& path, MeshFile& mesh);

/// Reads a Medit .mesh file (ASCII). Empty on success, else why not.
std::string ReadMedit(const std::string& path, MeshFile& mesh);

/// A polygon surface as read from a file (any polygons, unchecked: the
/// mesher's repair and checks decide what they bound).
struct SurfaceFile
{
  std::vector<Vec3> points;
  std::vector<std::vector<int>> polygons; ///< 0-based point indices
};

/**
 * Reads an Object File Format surface (.off, ASCII: Princeton's shape
 * benchmark, CGAL's and libigl's data; the COFF, NOFF, CNOFF and STOFF
 * headers, whose extra per-vertex values and per-face colours are
 * ignored; '#' comments). Empty on success, else why not (one sentence):
 * a binary OFF, a count or index out of range, a truncated file.
 */
std::string ReadOFF(const std::string& path, SurfaceFile& surface);

/**
 * Reads the polygons of a Wavefront .obj file: `v x y z [w]` and
 * `f a b c ...`, whose corners may be `v`, `v/vt`, `v//vn` or `v/vt/vn`,
 * 1-based or negative (relative to the last vertex read). Every other
 * statement (groups, objects, materials, even `usemtl` with no name as
 * Rhino writes it, smoothing groups, lines, points, texture coordinates
 * and normals) is skipped; a trailing '\' continues a line. Empty on
 * success, else why not (one sentence): a vertex that is not 3 numbers, a
 * corner out of range.
 */
std::string ReadOBJ(const std::string& path, SurfaceFile& surface);

} // namespace odt

#endif
