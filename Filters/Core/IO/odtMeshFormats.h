// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMeshFormats.h
 * @brief Tetrahedral meshes with tagged boundaries in the text formats FEM
 *        codes read: Gmsh MSH 4.1 and 2.2, Abaqus input (.inp), Medit (.mesh).
 *
 * Plain C++ on a plain description (FemMesh), so that the formats are
 * tested without VTK. What each format gets:
 *
 * | format | volume groups (RegionId) | boundary tags (BoundaryId) |
 * |---|---|---|
 * | MSH 4.1 / 2.2 | one volume entity and physical volume per region | one surface entity and physical surface per boundary id, with its triangles |
 * | Abaqus | one ELSET per region (`Region<id>`) on the C3D4 elements | a node set (`Boundary<id>`) and an element-based surface (`*SURFACE, NAME=Boundary<id>`: element, face S1..S4) per boundary id |
 * | Medit | the tetrahedra's reference | the triangles' reference |
 *
 * All use 1-based ids and VTK's tetrahedron node order, which is also
 * Gmsh's, Abaqus' and Exodus' (no permutation). Coordinates are written with
 * 17 significant digits, so a file read back gives the same doubles.
 */
#ifndef odtMeshFormats_h
#define odtMeshFormats_h

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace odt
{

/// A tetrahedral mesh as the FEM formats see it.
struct FemMesh
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::int64_t, 4>> tets; ///< 0-based point ids, positive orientation
  /// Per tetrahedron: its volume group, >= 1. Empty: every tetrahedron is in group 1.
  std::vector<int> regionIds;
  struct Face
  {
    std::int64_t tet = -1;                      ///< 0-based tetrahedron
    int face = -1;                              ///< 0..3, odt::TetFaces' numbering
    std::array<std::int64_t, 3> vertices = {}; ///< 0-based point ids, outward
    int id = 1;                                 ///< BoundaryId, >= 1
  };
  std::vector<Face> boundary;
  /// Lines written as comments where the format has them (Abaqus, Medit).
  std::vector<std::string> comments;

  int RegionOf(std::size_t tet) const { return this->regionIds.empty() ? 1 : this->regionIds[tet]; }
  /// The distinct region ids, increasing.
  std::vector<int> Regions() const;
  /// The distinct boundary ids, increasing.
  std::vector<int> BoundaryIds() const;
  /// Empty when the mesh can be written; otherwise the first problem (ids
  /// out of range, ids below 1, a face that does not belong to its tet).
  std::string Check() const;
};

/// Gmsh MSH 4.1 (`version22` false) or 2.2, ASCII.
void WriteGmsh(std::ostream& out, const FemMesh& mesh, bool version22);
/// Abaqus/CalculiX input file (nodes, C3D4 elements, sets, surfaces).
void WriteAbaqus(std::ostream& out, const FemMesh& mesh);
/// Medit / INRIA .mesh, version 2 (double precision), ASCII.
void WriteMedit(std::ostream& out, const FemMesh& mesh);

} // namespace odt

#endif
