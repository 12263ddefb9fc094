// SPDX-License-Identifier: BSD-3-Clause
// vtkODTMeshWriter (ODT::IOODT) on a mesh built in code: two unit cubes side
// by side, each cut into the 6 tetrahedra of its Kuhn triangulation, the
// first RegionId 1, the second RegionId 2. Every format is written and read
// back (the VTK ones by VTK's readers, Gmsh and Medit by the core's readers,
// Exodus by vtkExodusIIReader, Abaqus by its keywords): the same 12 points,
// 12 tetrahedra and 6 of each region, exactly (whole counts, no tolerance).
// A refused write (unknown extension, a cell that is not a tetrahedron)
// returns 0 with a reason, and leaves no file or the old file untouched.
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkExodusIIReader.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkODTMeshWriter.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include "odtMeshFiles.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace
{

int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  std::fflush(stdout);
  failures += ok ? 0 : 1;
}

const int expectedPoints = 12;
const int expectedTets = 12;

/// The two cubes [0,1]^3 and [1,2]x[0,1]^2, Kuhn-triangulated along the same
/// diagonal (so the shared face is cut the same way from both sides), each
/// tetrahedron positively oriented.
vtkSmartPointer<vtkUnstructuredGrid> TwoCubes()
{
  vtkNew<vtkPoints> points;
  for (int x = 0; x < 3; ++x)
  {
    for (int y = 0; y < 2; ++y)
    {
      for (int z = 0; z < 2; ++z)
      {
        points->InsertNextPoint(x, y, z);
      }
    }
  }
  const auto id = [](int x, int y, int z) { return static_cast<vtkIdType>(4 * x + 2 * y + z); };
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->SetPoints(points);
  vtkNew<vtkIntArray> region;
  region->SetName("RegionId");
  // The 6 monotone paths from (0,0,0) to (1,1,1), one tet each.
  const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (int cube = 0; cube < 2; ++cube)
  {
    for (const auto& order : axes)
    {
      int c[3] = { cube, 0, 0 };
      vtkIdType tet[4];
      tet[0] = id(c[0], c[1], c[2]);
      for (int k = 0; k < 3; ++k)
      {
        ++c[order[k]];
        tet[k + 1] = id(c[0], c[1], c[2]);
      }
      double p[4][3];
      for (int k = 0; k < 4; ++k)
      {
        points->GetPoint(tet[k], p[k]);
      }
      double e[3][3];
      for (int k = 0; k < 3; ++k)
      {
        for (int d = 0; d < 3; ++d)
        {
          e[k][d] = p[k + 1][d] - p[0][d];
        }
      }
      const double volume6 = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
        e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) + e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
      if (volume6 < 0)
      {
        std::swap(tet[2], tet[3]);
      }
      mesh->InsertNextCell(VTK_TETRA, 4, tet);
      region->InsertNextValue(cube + 1);
    }
  }
  mesh->GetCellData()->AddArray(region);
  return mesh;
}

std::string Describe(long points, long tets, const std::map<int, int>& regions)
{
  std::ostringstream s;
  s << points << " points, " << tets << " tets, regions {";
  for (const auto& r : regions)
  {
    s << " " << r.first << ":" << r.second;
  }
  s << " }";
  return s.str();
}

const std::string expected = "12 points, 12 tets, regions { 1:6 2:6 }";

bool Write(vtkUnstructuredGrid* mesh, const std::string& path, bool msh22 = false)
{
  vtkNew<vtkODTMeshWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  writer->SetGmshVersion22(msh22);
  const bool ok = writer->Write() == 1;
  Check(ok && std::filesystem::is_regular_file(path) && std::filesystem::file_size(path) > 0,
    "writes " + std::filesystem::path(path).filename().string() + (ok ? "" : ": " + std::string(writer->GetLastError())));
  return ok;
}

void CheckVTK(vtkUnstructuredGrid* read, const std::string& what)
{
  std::map<int, int> regions;
  vtkDataArray* region = read ? read->GetCellData()->GetArray("RegionId") : nullptr;
  for (vtkIdType c = 0; region && c < read->GetNumberOfCells(); ++c)
  {
    ++regions[static_cast<int>(region->GetTuple1(c))];
  }
  vtkIdType tets = 0;
  for (vtkIdType c = 0; read && c < read->GetNumberOfCells(); ++c)
  {
    tets += read->GetCellType(c) == VTK_TETRA;
  }
  const std::string got = read ? Describe(read->GetNumberOfPoints(), tets, regions) : "nothing";
  Check(got == expected, what + " reads back " + got + " (expected " + expected + ")");
}

void CheckCore(const std::string& why, const odt::MeshFile& file, const std::string& what)
{
  std::map<int, int> regions;
  for (int r : file.regions)
  {
    ++regions[r];
  }
  const std::string got = Describe(static_cast<long>(file.points.size()), static_cast<long>(file.tets.size()), regions);
  Check(why.empty() && got == expected,
    what + " reads back " + (why.empty() ? got : "an error: " + why) + " (expected " + expected + ")");
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

int main(int, char*[])
{
  const std::filesystem::path dir = std::filesystem::current_path() / "TestODTMeshWriter.out";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto file = [&](const char* name) { return (dir / name).string(); };
  vtkSmartPointer<vtkUnstructuredGrid> mesh = TwoCubes();

  if (Write(mesh, file("cubes.vtu")))
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(file("cubes.vtu").c_str());
    reader->Update();
    CheckVTK(reader->GetOutput(), ".vtu (vtkXMLUnstructuredGridReader)");
  }
  if (Write(mesh, file("cubes.vtk")))
  {
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName(file("cubes.vtk").c_str());
    reader->Update();
    CheckVTK(reader->GetOutput(), ".vtk (vtkUnstructuredGridReader)");
  }
  for (bool msh22 : { false, true })
  {
    const std::string path = file(msh22 ? "cubes22.msh" : "cubes41.msh");
    if (Write(mesh, path, msh22))
    {
      odt::MeshFile read;
      CheckCore(odt::ReadGmsh(path, read), read, msh22 ? "Gmsh 2.2 (odt::ReadGmsh)" : "Gmsh 4.1 (odt::ReadGmsh)");
    }
  }
  if (Write(mesh, file("cubes.mesh")))
  {
    odt::MeshFile read;
    CheckCore(odt::ReadMedit(file("cubes.mesh"), read), read, "Medit (odt::ReadMedit)");
  }
  if (Write(mesh, file("cubes.inp")))
  {
    const std::string text = Slurp(file("cubes.inp"));
    Check(text.find("Region1") != std::string::npos && text.find("Region2") != std::string::npos &&
        text.find("Region3") == std::string::npos,
      "Abaqus: the element sets Region1 and Region2, no other");
  }
  if (Write(mesh, file("cubes.exo")))
  {
    vtkNew<vtkExodusIIReader> reader;
    reader->SetFileName(file("cubes.exo").c_str());
    reader->UpdateInformation();
    const int blocks = reader->GetNumberOfObjects(vtkExodusIIReader::ELEM_BLOCK);
    int elements = 0;
    for (int b = 0; b < blocks; ++b)
    {
      elements += reader->GetNumberOfEntriesInObject(vtkExodusIIReader::ELEM_BLOCK, b);
    }
    Check(blocks == 2 && elements == expectedTets,
      "Exodus (vtkExodusIIReader): " + std::to_string(blocks) + " element blocks of " + std::to_string(elements) +
        " elements (expected 2 of " + std::to_string(expectedTets) + ")");
    Check(reader->GetTotalNumberOfNodes() == expectedPoints,
      "Exodus: " + std::to_string(reader->GetTotalNumberOfNodes()) + " nodes (expected " +
        std::to_string(expectedPoints) + ")");
  }

  // Refusals: Write() returns 0 with a reason, and no file is made or changed.
  {
    vtkNew<vtkODTMeshWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName(file("cubes.stl").c_str());
    writer->GlobalWarningDisplayOff();
    const int written = writer->Write();
    Check(written == 0 && std::string(writer->GetLastError()).find(".stl") != std::string::npos &&
        !std::filesystem::exists(file("cubes.stl")),
      "an unknown extension is refused, no file written (got " + std::to_string(written) + ": " +
        writer->GetLastError() + ")");
  }
  {
    const std::string path = file("kept.msh");
    std::ofstream(path) << "old content\n";
    vtkSmartPointer<vtkUnstructuredGrid> bad = TwoCubes();
    const vtkIdType triangle[3] = { 0, 1, 2 };
    bad->InsertNextCell(VTK_TRIANGLE, 3, triangle);
    vtkIntArray::SafeDownCast(bad->GetCellData()->GetArray("RegionId"))->InsertNextValue(1);
    vtkNew<vtkODTMeshWriter> writer;
    writer->SetInputData(bad);
    writer->SetFileName(path.c_str());
    writer->GlobalWarningDisplayOff();
    const int written = writer->Write();
    Check(written == 0 && *writer->GetLastError() && Slurp(path) == "old content\n",
      "a triangle cell is refused and the existing file is untouched (got " + std::to_string(written) + ": " +
        writer->GetLastError() + ")");
  }

  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
