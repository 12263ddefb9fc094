// SPDX-License-Identifier: BSD-3-Clause
// The FEM formats (odtMeshFormats.h) and the boundary faces they are built
// from (odtBoundaryFaces.h), on two tetrahedra sharing a face, one per
// region, each region's outer faces tagged with its own boundary id:
//  - ExtractBoundaryFaces: the 6 outer faces, not the shared one, outward
//    (the face normal points away from the tet's fourth vertex);
//  - Gmsh 4.1: 2 physical surfaces and 2 physical volumes, one node block
//    per entity, every element once with its region's/tag's entity;
//  - Gmsh 2.2: element lines with (physical, elementary) tags;
//  - Abaqus: one element set per region, each surface's element faces are
//    the tagged faces (decoded with the C3D4 face table of the manual);
//  - Medit: triangle and tetrahedron references;
//  - FemMesh::Check refuses ids below 1 and faces not of their tet;
//  - coordinates are written with round-trip precision.
#include "odtBoundaryFaces.h"
#include "odtMeshFormats.h"
#include "odtTestCheck.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>

using namespace odt;

namespace
{

void Check(bool ok, const std::string& what)
{
  odt::test::Check(ok, what.c_str());
}

FemMesh TwoTets()
{
  FemMesh m;
  // 0.1 has no exact binary value: it shows the round-trip precision.
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.1, 0.9, 1.0 / 3.0 } };
  // Tet 0 positive (0,1,2 counter-clockwise seen from 3); tet 1 on the
  // other side of face (1,2,3).
  m.tets = { { 0, 1, 2, 3 }, { 1, 2, 3, 4 } };
  m.regionIds = { 1, 2 };
  return m;
}

double Signed(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
  const std::array<double, 3>& d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] },
               w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

int Count(const std::string& text, const std::string& what)
{
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
  {
    ++n;
  }
  return n;
}

} // namespace

int main()
{
  FemMesh mesh = TwoTets();
  // The second tet must be positive too for the test to mean anything.
  if (Signed(mesh.points[1], mesh.points[2], mesh.points[3], mesh.points[4]) < 0)
  {
    std::swap(mesh.tets[1][0], mesh.tets[1][1]);
  }
  Check(Signed(mesh.points[0], mesh.points[1], mesh.points[2], mesh.points[3]) > 0 &&
      Signed(mesh.points[mesh.tets[1][0]], mesh.points[mesh.tets[1][1]], mesh.points[mesh.tets[1][2]],
        mesh.points[mesh.tets[1][3]]) > 0,
    "both test tets are positively oriented");

  std::vector<Tetrahedron> tets;
  for (const auto& t : mesh.tets)
  {
    tets.push_back({ static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2]), static_cast<int>(t[3]) });
  }
  const std::vector<BoundaryFace> faces = ExtractBoundaryFaces(tets);
  Check(faces.size() == 6, "ExtractBoundaryFaces: 6 outer faces of two tets sharing one");
  bool shared = false, outward = true, ofTet = true;
  for (const BoundaryFace& f : faces)
  {
    std::set<int> s(f.vertices.begin(), f.vertices.end());
    shared = shared || s == std::set<int>{ 1, 2, 3 };
    const auto& t = tets[f.tet];
    int fourth = -1;
    for (int v : t)
    {
      fourth = s.count(v) ? fourth : v;
    }
    // The face's right-hand normal points away from the tet's other vertex.
    outward = outward &&
      Signed(mesh.points[f.vertices[0]], mesh.points[f.vertices[1]], mesh.points[f.vertices[2]], mesh.points[fourth]) <
        0;
    std::set<int> own = { t[TetFaces[f.face][0]], t[TetFaces[f.face][1]], t[TetFaces[f.face][2]] };
    ofTet = ofTet && own == s;
    mesh.boundary.push_back({ f.tet, f.face, { f.vertices[0], f.vertices[1], f.vertices[2] }, f.tet == 0 ? 1 : 2 });
  }
  Check(!shared, "the shared face is not a boundary face");
  Check(outward, "every boundary face is outward");
  Check(ofTet, "every boundary face is face `face` of its tet");
  Check(mesh.Check().empty(), "the two-tet mesh passes FemMesh::Check: '" + mesh.Check() + "'");
  Check(mesh.Regions() == std::vector<int>{ 1, 2 } && mesh.BoundaryIds() == std::vector<int>{ 1, 2 },
    "regions {1,2}, boundary ids {1,2}");

  {
    std::ostringstream out;
    WriteGmsh(out, mesh, false);
    const std::string s = out.str();
    Check(s.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0) == 0, "Gmsh 4.1: header");
    Check(s.find("$PhysicalNames\n4\n2 1 \"Boundary1\"\n2 2 \"Boundary2\"\n3 1 \"Region1\"\n3 2 \"Region2\"\n") !=
        std::string::npos,
      "Gmsh 4.1: physical names Boundary1, Boundary2, Region1, Region2");
    Check(s.find("$Entities\n0 0 2 2\n") != std::string::npos, "Gmsh 4.1: 2 surface and 2 volume entities");
    // Elements: 2 tets (tags 1, 2) in volume blocks, 6 triangles (3..8).
    Check(s.find("$Elements\n4 8 1 8\n") != std::string::npos, "Gmsh 4.1: 4 element blocks, 8 elements, tags 1..8");
    Check(s.find("3 1 4 1\n1 1 2 3 4\n") != std::string::npos, "Gmsh 4.1: tet 1 in volume 1");
    Check(Count(s, "2 1 2 3\n") == 1 && Count(s, "2 2 2 3\n") == 1, "Gmsh 4.1: 3 triangles in each surface");
    Check(s.find("0.10000000000000001") != std::string::npos && s.find("0.33333333333333331") != std::string::npos,
      "Gmsh 4.1: coordinates with 17 significant digits");
    std::ostringstream out22;
    WriteGmsh(out22, mesh, true);
    const std::string t = out22.str();
    Check(t.find("$MeshFormat\n2.2 0 8\n") == 0 && t.find("$Elements\n8\n1 4 2 1 1 1 2 3 4\n") != std::string::npos,
      "Gmsh 2.2: header, tet 1 with physical and elementary tag 1");
  }
  {
    std::ostringstream out;
    WriteAbaqus(out, mesh);
    const std::string s = out.str();
    Check(s.find("*ELEMENT, TYPE=C3D4, ELSET=Region1\n1, 1, 2, 3, 4\n*ELEMENT, TYPE=C3D4, ELSET=Region2\n") !=
        std::string::npos,
      "Abaqus: one C3D4 block per region");
    // Decode the surfaces with the manual's face table and compare.
    const std::map<int, std::array<int, 3>> table = { { 1, { 1, 2, 3 } }, { 2, { 1, 4, 2 } }, { 3, { 2, 4, 3 } },
      { 4, { 3, 4, 1 } } };
    bool all = true;
    int decoded = 0;
    for (const FemMesh::Face& f : mesh.boundary)
    {
      const int side = AbaqusFaceNumber(f.face);
      const std::string set = "Boundary" + std::to_string(f.id) + "_S" + std::to_string(side);
      const std::string block = "*ELSET, ELSET=" + set + "\n";
      const std::size_t at = s.find(block);
      const std::string elements = at == std::string::npos ? "" : s.substr(at + block.size(), s.find('*', at + 1) - at - block.size());
      all = all && elements.find(std::to_string(f.tet + 1)) != std::string::npos &&
        s.find(set + ", S" + std::to_string(side) + "\n") != std::string::npos;
      std::set<std::int64_t> viaTable, given(f.vertices.begin(), f.vertices.end());
      for (int n : table.at(side))
      {
        viaTable.insert(mesh.tets[f.tet][n - 1]);
      }
      decoded += viaTable == given;
    }
    Check(all, "Abaqus: each face is in its Boundary<id>_S<n> element set and surface");
    Check(decoded == 6, "Abaqus: S-numbers decode (manual's C3D4 table) to the tagged faces: " + std::to_string(decoded) +
        " of 6");
    Check(s.find("*NSET, NSET=Boundary1\n1, 2, 3, 4\n") != std::string::npos, "Abaqus: node set Boundary1");
  }
  {
    std::ostringstream out;
    WriteMedit(out, mesh);
    const std::string s = out.str();
    Check(s.find("MeshVersionFormatted 2\nDimension 3\nVertices\n5\n") == 0, "Medit: header, 5 vertices");
    Check(s.find("Tetrahedra\n2\n1 2 3 4 1\n") != std::string::npos, "Medit: tetrahedron with reference 1");
    Check(s.find("Triangles\n6\n") != std::string::npos && s.rfind("End\n") == s.size() - 4, "Medit: 6 triangles, End");
  }
  {
    FemMesh bad = mesh;
    bad.boundary[0].id = 0;
    Check(bad.Check().find("boundary ids must be at least 1") != std::string::npos, "Check refuses BoundaryId 0");
    bad = mesh;
    bad.regionIds[1] = -3;
    Check(bad.Check().find("region ids must be at least 1") != std::string::npos, "Check refuses RegionId -3");
    bad = mesh;
    bad.boundary[0].face = (bad.boundary[0].face + 1) % 4;
    Check(bad.Check().find("is not face") != std::string::npos, "Check refuses a face that is not of its tet");
    bad = mesh;
    bad.tets[1][3] = 99;
    Check(bad.Check().find("point id 99") != std::string::npos, "Check refuses a point id out of range");
  }
  return odt::test::Failures() == 0 ? 0 : 1;
}
