// SPDX-License-Identifier: BSD-3-Clause
// vtkODTSurfaceRepair and the SurfaceRepair property of vtkODTMesher and
// vtkODTSurfaceRemesher on broken surfaces made in code (issue 26):
// - the filter returns a closed, manifold, non-self-intersecting surface
//   with the counts and the distance in its field data;
// - the mesher meshes a broken surface by default (Auto) with a warning:
//   positive-volume tets, the repair's field data, the quality targets
//   where the surface allows them;
// - Auto on a valid surface gives the same mesh as Off, bit for bit;
// - an open sheet is refused with a clear error and an empty output.
#include "odtTestShapes.h"
#include "odtVTKTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkODTMesher.h"
#include "vtkODTSurfaceRemesher.h"
#include "vtkODTSurfaceRepair.h"
#include "vtkStringArray.h"

#include <cmath>
#include <limits>

using odttest::Check;

namespace
{

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

std::string FieldText(vtkDataObject* data, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

/// The polydata's triangles, as the core's surface.
odt::SurfaceMesh ToSurface(vtkPolyData* poly)
{
  odt::SurfaceMesh s;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    s.points.emplace_back(p[0], p[1], p[2]);
  }
  auto it = vtk::TakeSmartPointer(poly->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n == 3)
    {
      s.triangles.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
    }
  }
  return s;
}

/// A unit icosphere with two holes: a cap of 25° around +y and one of 40°
/// around -z (a scan's open base).
odt::SurfaceMesh HoledSphere()
{
  const odt::SurfaceMesh sphere = odt::test::Icosphere(4);
  odt::SurfaceMesh s;
  s.points = sphere.points;
  for (const odt::Triangle& t : sphere.triangles)
  {
    const odt::Vec3 c = ((sphere.points[t[0]] + sphere.points[t[1]] + sphere.points[t[2]]) / 3.0).normalized();
    if (c.y() < std::cos(25.0 * M_PI / 180.0) && -c.z() < std::cos(40.0 * M_PI / 180.0))
    {
      s.triangles.push_back(t);
    }
  }
  return s;
}

odt::SurfaceMesh TwoSpheres()
{
  odt::SurfaceMesh s;
  odt::test::AddComponent(s, odt::test::Icosphere(3), odt::Vec3(-0.5, 0, 0));
  odt::test::AddComponent(s, odt::test::Icosphere(3), odt::Vec3(0.5, 0, 0));
  return s;
}

template <typename Filter>
std::pair<std::string, std::string> Run(Filter* filter)
{
  vtkNew<odttest::MessageCatcher> catcher;
  filter->AddObserver(vtkCommand::ErrorEvent, catcher);
  filter->AddObserver(vtkCommand::WarningEvent, catcher);
  filter->Update();
  return { catcher->Errors, catcher->Warnings };
}

void TestRepairFilter()
{
  std::printf("vtkODTSurfaceRepair on a sphere with two holes\n");
  vtkNew<vtkODTSurfaceRepair> repair;
  repair->SetInputData(odttest::ToPolyData(HoledSphere()));
  const auto messages = Run(repair.GetPointer());
  vtkPolyData* out = repair->GetOutput();
  odt::SurfaceMesh s = ToSurface(out);
  const odt::SurfaceReport check = odt::CheckAndRepairSurface(s);
  std::printf("  %s\n", FieldText(out, "SurfaceRepairs").c_str());
  Check(messages.first.empty(), "no error");
  Check(check.ok && check.reorientedTriangles == 0 && !check.flipped, "closed, manifold, outward, no self-intersection");
  Check(Field(out, "HolesFilled") == 2, "HolesFilled = 2");
  Check(Field(out, "SurfaceDistance") <= 1e-3, "SurfaceDistance within the default tolerance 1e-3");
  Check(!FieldText(out, "SurfaceRepairs").empty() && out->GetPointData()->GetArray("InputPointId"),
    "SurfaceRepairs text and InputPointId");

  std::printf("vtkODTSurfaceRepair on an open sheet: an error\n");
  odt::SurfaceMesh sheet;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j)
      sheet.points.emplace_back(i, j, 0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
    {
      const int a = i * 5 + j;
      sheet.triangles.push_back({ a, a + 5, a + 6 });
      sheet.triangles.push_back({ a, a + 6, a + 1 });
    }
  vtkNew<vtkODTSurfaceRepair> bad;
  bad->SetInputData(odttest::ToPolyData(sheet));
  const auto badMessages = Run(bad.GetPointer());
  Check(badMessages.first.find("no volume") != std::string::npos && bad->GetOutput()->GetNumberOfCells() == 0,
    "open sheet: error 'encloses no volume', empty output");
  vtkNew<vtkODTSurfaceRepair> badParameter;
  badParameter->SetInputData(odttest::ToPolyData(sheet));
  badParameter->SetSurfaceTolerance(0.0);
  Check(Run(badParameter.GetPointer()).first.find("SurfaceTolerance") != std::string::npos,
    "SurfaceTolerance 0: an error naming the property");
}

void TestMesherRepairsByDefault()
{
  std::printf("vtkODTMesher, defaults (SurfaceRepair Auto), on two interpenetrating spheres\n");
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(odttest::ToPolyData(TwoSpheres()));
  Check(mesher->GetSurfaceRepair() == vtkODTMesher::SURFACE_REPAIR_AUTO && mesher->GetSurfaceTolerance() == 1e-3,
    "defaults: Auto, 1e-3");
  if (odttest::Reduced())
  {
    mesher->SetNumberOfInteriorPoints(400); // reduced: 400 of the default 1000
  }
  const auto messages = Run(mesher.GetPointer());
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  std::printf("  warnings: %s\n  %s\n", messages.second.c_str(), FieldText(mesh, "SurfaceRepairs").c_str());
  Check(messages.first.empty() && mesh->GetNumberOfCells() > 0, "a mesh, no error");
  Check(messages.second.find("wrapped") != std::string::npos, "a warning says the surface was wrapped");
  Check(Field(mesh, "IntersectionsResolved") > 0, "IntersectionsResolved > 0 in the field data");
  Check(Field(mesh, "SurfaceDistance") <= 1e-3, "SurfaceDistance within the tolerance");
  const odttest::MeshCheck c = odttest::CheckMesh(mesh, odttest::ToPolyData(TwoSpheres()));
  Check(c.nonTetra == 0 && c.nonPositive == 0, "tetrahedra only, all of positive volume");
  // Union of two unit balls at distance 1, 7.07; the level-3 icospheres
  // inscribed in them lose 1.6% of it, the boundary remeshing a little more.
  const double exact = 2.0 * 4.0 / 3.0 * M_PI - M_PI * 5.0 / 12.0;
  std::printf("  volume %.4f (union of the balls %.4f); dihedral %.1f..%.1f deg, mean radius ratio %.3f\n",
    c.volume, exact, Field(mesh, "MinDihedralAngle"), Field(mesh, "MaxDihedralAngle"),
    Field(mesh, "MeanRadiusRatio"));
  Check(std::abs(c.volume - exact) < 0.04 * exact, "volume of the union within 4%");
  Check(Field(mesh, "MinDihedralAngle") >= 10.0, "no tet below 10 degrees");
  Check(Field(mesh, "MeanRadiusRatio") >= 0.85, "mean radius ratio at least 0.85");

  std::printf("vtkODTMesher, SurfaceRepair Off, on the same: refused as before\n");
  vtkNew<vtkODTMesher> off;
  off->SetInputData(odttest::ToPolyData(TwoSpheres()));
  off->SetSurfaceRepair(vtkODTMesher::SURFACE_REPAIR_OFF);
  const auto offMessages = Run(off.GetPointer());
  Check(offMessages.first.find("intersect") != std::string::npos && off->GetOutput()->GetNumberOfCells() == 0,
    "Off: the crossing error, empty output");

  std::printf("vtkODTMesher, input triangles kept, on a sphere with holes\n");
  vtkNew<vtkODTMesher> kept;
  kept->SetInputData(odttest::ToPolyData(HoledSphere()));
  kept->SetRemeshBoundary(false);
  kept->SetNumberOfInteriorPoints(300);
  const auto keptMessages = Run(kept.GetPointer());
  vtkUnstructuredGrid* keptMesh = kept->GetOutput();
  const odttest::MeshCheck k = odttest::CheckMesh(keptMesh, odttest::ToPolyData(HoledSphere()));
  Check(keptMessages.first.empty() && keptMesh->GetNumberOfCells() > 0 && k.nonPositive == 0,
    "a mesh of positive tets");
  Check(Field(keptMesh, "HolesFilled") == 2, "HolesFilled = 2 in the mesh's field data");
  Check(vtkPolyData::SafeDownCast(kept->GetOutputDataObject(2))->GetNumberOfCells() > 0, "a boundary output");
}

void TestValidIdenticalToOff(const std::string& data)
{
  for (const char* name : { "cube_coarse.vtp", "sphere.vtp" })
  {
    std::printf("Auto vs Off on the valid %s: the same mesh, bit for bit\n", name);
    vtkSmartPointer<vtkUnstructuredGrid> meshes[2];
    for (int mode = 0; mode < 2; ++mode)
    {
      vtkNew<vtkODTMesher> mesher;
      mesher->SetInputData(odttest::ReadSurface(data + "/" + name));
      mesher->SetNumberOfInteriorPoints(200);
      mesher->SetSurfaceRepair(mode);
      mesher->Update();
      meshes[mode] = vtkSmartPointer<vtkUnstructuredGrid>::New();
      meshes[mode]->DeepCopy(mesher->GetOutput());
    }
    bool same = meshes[0]->GetNumberOfPoints() == meshes[1]->GetNumberOfPoints() &&
      meshes[0]->GetNumberOfCells() == meshes[1]->GetNumberOfCells() && meshes[0]->GetNumberOfCells() > 0;
    for (vtkIdType i = 0; same && i < meshes[0]->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      meshes[0]->GetPoint(i, p);
      meshes[1]->GetPoint(i, q);
      same = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
    }
    for (vtkIdType c = 0; same && c < meshes[0]->GetNumberOfCells(); ++c)
    {
      vtkIdType n0, n1;
      const vtkIdType *a, *b;
      meshes[0]->GetCellPoints(c, n0, a);
      meshes[1]->GetCellPoints(c, n1, b);
      same = n0 == n1 && std::equal(a, a + n0, b);
    }
    Check(same, std::string(name) + ": identical points and tetrahedra");
    Check(FieldText(meshes[1], "SurfaceRepairs").find("not repaired") != std::string::npos,
      std::string(name) + ": SurfaceRepairs says not repaired");
  }
}

void TestRemesherRepairs()
{
  std::printf("vtkODTSurfaceRemesher, defaults, on a sphere with holes\n");
  vtkNew<vtkODTSurfaceRemesher> remesher;
  remesher->SetInputData(odttest::ToPolyData(HoledSphere()));
  remesher->SetNumberOfSurfacePoints(800);
  const auto messages = Run(remesher.GetPointer());
  vtkPolyData* out = remesher->GetOutput();
  odt::SurfaceMesh s = ToSurface(out);
  Check(messages.first.empty() && odt::CheckAndRepairSurface(s).ok, "a valid remeshed surface, no error");
  Check(messages.second.find("repaired") != std::string::npos, "a warning says it was repaired");
  Check(Field(out, "HolesFilled") == 2, "HolesFilled = 2");
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Data";
  if (odttest::Reduced())
  {
    std::printf("reduced (ODT_TEST_REDUCED): the default mesher on the two spheres with 400 of 1000 interior "
                "points\n");
  }
  TestRepairFilter();
  TestMesherRepairsByDefault();
  TestValidIdenticalToOff(data);
  TestRemesherRepairs();
  std::printf("%d failure(s)\n", odttest::Failures());
  return odttest::Failures() == 0 ? 0 : 1;
}
