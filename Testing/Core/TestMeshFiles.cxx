// SPDX-License-Identifier: BSD-3-Clause
// The .msh (Gmsh 2.2 and 4.1, ASCII) and .mesh (Medit) readers
// (odtMeshFiles.h) on small files written here, as Gmsh and Medit write
// them: two tetrahedra of two regions next to boundary triangles, lines and
// points, sparse node tags; the nodes, the tets (0-based, in the file's node
// order), the regions (physical groups; elementary entities without them;
// Medit references) and the skipped elements; binary and broken files are
// refused with a reason.
#include "odtMeshFiles.h"
#include "odtTestCheck.h"

#include <cstdio>
#include <fstream>
#include <string>

using namespace odt;
using odt::test::Check;

namespace
{

std::string Write(const std::string& name, const std::string& text)
{
  const std::string path = "TestMeshFiles_" + name;
  std::ofstream(path) << text;
  return path;
}

/// The two tets every file describes: nodes (0,0,0), (1,0,0), (0,1,0),
/// (0,0,1), (1,1,1) in that order, tets (0,1,2,3) and (1,2,3,4).
void CheckTwoTets(const char* what, const std::string& error, const MeshFile& m, int region0, int region1,
  long skipped)
{
  const std::string label = what;
  Check(error.empty(), (label + ": read (" + error + ")").c_str());
  Check(m.points.size() == 5 && m.points[4] == Vec3(1, 1, 1) && m.points[1] == Vec3(1, 0, 0),
    (label + ": 5 nodes in file order").c_str());
  Check(m.tets.size() == 2 && m.tets[0] == Tetrahedron{ 0, 1, 2, 3 } && m.tets[1] == Tetrahedron{ 1, 2, 3, 4 },
    (label + ": 2 tetrahedra on 0-based node indices").c_str());
  Check(m.regions.size() == 2 && m.regions[0] == region0 && m.regions[1] == region1,
    (label + ": regions " + std::to_string(region0) + ", " + std::to_string(region1)).c_str());
  Check(m.skippedElements == skipped, (label + ": " + std::to_string(skipped) + " other elements skipped").c_str());
}

const char* const Gmsh22 = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
2
3 5 "inner"
3 6 "outer"
$EndPhysicalNames
$Nodes
5
10 0 0 0
20 1 0 0
30 0 1 0
40 0 0 1
50 1 1 1
$EndNodes
$Elements
4
1 15 2 0 1 10
2 2 2 0 7 10 20 30
3 4 2 5 1 10 20 30 40
4 4 2 0 2 20 30 40 50
$EndElements
)";

const char* const Gmsh41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Entities
1 0 1 2
1 0 0 0 0
1 0 0 0 1 1 1 0 0
1 0 0 0 1 1 1 1 9 0
2 0 0 0 1 1 1 1 7 1 1
3 0 0 0 1 1 1 0 1 1
$EndEntities
$Nodes
2 5 1 9
0 1 0 1
1
0 0 0
3 2 0 4
3
4
5
9
1 0 0
0 1 0
0 0 1
1 1 1
$EndNodes
$Elements
3 3 1 3
2 1 2 1
1 1 3 4
3 2 4 1
2 1 3 4 5
3 3 4 1
3 3 4 5 9
$EndElements
)";

const char* const Medit = R"(MeshVersionFormatted 2
Dimension
3
# Set of Vertices (a comment, as TetGen writes them, naming a keyword)
Vertices
5
0 0 0 0
1 0 0 0
0 1 0 0
0 0 1 0
1 1 1 0
Triangles
1
1 2 3 4
Tetrahedra
2
1 2 3 4 1
2 3 4 5 2
End
)";

void TestReaders()
{
  MeshFile m;
  std::string error = ReadGmsh(Write("22.msh", Gmsh22), m);
  // Tet 1: physical 5; tet 2: no physical group (0), its elementary entity 2.
  CheckTwoTets("Gmsh 2.2", error, m, 5, 2, 2);
  error = ReadGmsh(Write("41.msh", Gmsh41), m);
  // Volume 2 has physical group 7; volume 3 has none: its tag.
  CheckTwoTets("Gmsh 4.1", error, m, 7, 3, 1);
  error = ReadMedit(Write("medit.mesh", Medit), m);
  CheckTwoTets("Medit", error, m, 1, 2, 1);
}

void TestRefusals()
{
  MeshFile m;
  std::string error = ReadGmsh(Write("binary.msh", "$MeshFormat\n4.1 1 8\n"), m);
  std::printf("  binary: %s\n", error.c_str());
  Check(error.find("binary") != std::string::npos, "a binary .msh is refused, saying how to save ASCII");
  error = ReadGmsh(Write("old.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"), m);
  Check(error.find("3.0") != std::string::npos, "an unsupported Gmsh version is named");
  error = ReadGmsh(Write("nomesh.msh", "hello\n"), m);
  Check(error.find("not a Gmsh mesh") != std::string::npos, "a file that is not Gmsh's is refused");
  std::string broken = Gmsh22;
  broken.replace(broken.find("4 4 2 0 2 20 30 40 50"), 21, "4 4 2 0 2 20 30 40 60");
  error = ReadGmsh(Write("broken.msh", broken), m);
  std::printf("  undefined node: %s\n", error.c_str());
  Check(error.find("node 60") != std::string::npos, "a tet on an undefined node is refused, naming it");
  std::string truncated = Gmsh41;
  truncated.resize(truncated.find("3 3 4 5 9"));
  error = ReadGmsh(Write("truncated.msh", truncated), m);
  std::printf("  truncated: %s\n", error.c_str());
  Check(!error.empty(), "a truncated file is refused");
  std::string badMedit = Medit;
  badMedit.replace(badMedit.find("2 3 4 5 2"), 9, "2 3 4 8 2");
  error = ReadMedit(Write("bad.mesh", badMedit), m);
  Check(error.find("vertex 8") != std::string::npos, "a Medit tet on a missing vertex is refused");
  error = ReadMedit("no/such/file.mesh", m);
  Check(error.find("cannot open") != std::string::npos, "a missing file is refused");
}

} // namespace

int main()
{
  TestReaders();
  TestRefusals();
  std::printf("%d failure(s)\n", odt::test::Failures());
  return odt::test::Failures() == 0 ? 0 : 1;
}
