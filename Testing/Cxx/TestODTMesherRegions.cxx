// SPDX-License-Identifier: BSD-3-Clause
// vtkODTMesher on surfaces with several closed components (issue 12):
// nested spheres (a cavity: the volume is the difference), two disjoint
// cubes, a cube with two cavities, a sphere inside a cavity inside a sphere.
// With the input triangles kept: tets only, positive volumes, the boundary
// faces are exactly the input triangles, the volume is that between the
// surfaces (1e-9 relative), the RegionId cell array has one id per body and
// each region's tets add up to that body's volume; some components come
// inside out and are repaired with a warning. The cube with two cavities
// also in the default mode (boundary remeshed): every component remeshed,
// closed, on the input. A shell too thin for the remesher falls back to the
// input triangles with a warning. Crossing components are refused with a
// clear error.
#include "odtTestShapes.h"
#include "odtVTKTestUtilities.h"
#include "vtkFieldData.h"
#include "vtkODTMesher.h"

#include <cmath>
#include <vector>

using odttest::Check;

namespace
{

struct Body
{
  std::string name;
  odt::SurfaceMesh surface;
  int regions;
  std::vector<double> regionVolumes; ///< expected, in RegionId order
};

vtkSmartPointer<vtkUnstructuredGrid> Mesh(vtkPolyData* surface, bool remesh, int points, odttest::MessageCatcher* catcher,
  int repair = vtkODTMesher::SURFACE_REPAIR_AUTO)
{
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetSurfaceRepair(repair);
  mesher->SetRemeshBoundary(remesh);
  mesher->SetNumberOfInteriorPoints(points);
  mesher->SetOptimizerToLBFGS();
  mesher->SetMaxIterations(odttest::Reduced() ? 3 : 20);
  mesher->SetRandomSeed(2);
  mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  mesher->AddObserver(vtkCommand::WarningEvent, catcher);
  mesher->Update();
  vtkSmartPointer<vtkUnstructuredGrid> out = mesher->GetOutput();
  return out;
}

/// Reduced (the sanitizer tier): a quarter of the interior points where
/// the boundary is remeshed. Not with the input triangles kept: few interior
/// points behind the nested spheres' 800 boundary vertices made that case
/// slower (442 s under ASan at 100 points), not faster.
int Points(int n)
{
  return odttest::Reduced() ? n / 4 : n;
}

void RunKept(const Body& body, int points)
{
  std::printf("--- %s, input triangles kept\n", body.name.c_str());
  vtkSmartPointer<vtkPolyData> surface = odttest::ToPolyData(body.surface);
  vtkNew<odttest::MessageCatcher> catcher;
  vtkSmartPointer<vtkUnstructuredGrid> mesh = Mesh(surface, false, points, catcher);
  Check(catcher->Errors.empty() && mesh->GetNumberOfCells() > 0, "a mesh, no error (" + catcher->Errors + ")");
  if (!catcher->Warnings.empty())
  {
    std::printf("  warnings: %s", catcher->Warnings.c_str());
  }
  const odttest::MeshCheck c = odttest::CheckMesh(mesh, surface);
  double expected = 0.0;
  for (const double v : body.regionVolumes)
  {
    expected += v;
  }
  std::printf("  %lld points, %lld tets, volume %.12f, expected %.12f\n",
    static_cast<long long>(mesh->GetNumberOfPoints()), static_cast<long long>(mesh->GetNumberOfCells()), c.volume,
    expected);
  Check(c.nonTetra == 0 && c.nonPositive == 0, "tetrahedra only, every one of positive volume");
  Check(c.boundaryIsInput, "the boundary faces are exactly the input triangles, cavity walls included");
  Check(std::abs(c.volume - expected) <= 1e-9 * expected,
    "the volume is that between the surfaces (1e-9 relative): every body meshed, cavities empty");
  vtkDataArray* region = mesh->GetCellData()->GetArray("RegionId");
  vtkDataArray* volume = mesh->GetCellData()->GetArray("Volume");
  vtkDataArray* regions = mesh->GetFieldData()->GetArray("Regions");
  Check(region && volume && regions && regions->GetTuple1(0) == body.regions,
    "RegionId per cell, field data Regions = " + std::to_string(body.regions));
  if (!region || !volume)
  {
    return;
  }
  std::vector<double> sum(body.regions, 0.0);
  bool inRange = true;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    const int r = static_cast<int>(region->GetTuple1(cell)) - 1; // RegionId counts from 1
    inRange = inRange && r >= 0 && r < body.regions;
    if (r >= 0 && r < body.regions)
    {
      sum[r] += volume->GetTuple1(cell);
    }
  }
  bool volumes = inRange;
  for (int r = 0; r < body.regions; ++r)
  {
    std::printf("  RegionId %d: volume %.12f, expected %.12f\n", r + 1, sum[r], body.regionVolumes[r]);
    volumes = volumes && std::abs(sum[r] - body.regionVolumes[r]) <= 1e-9 * body.regionVolumes[r];
  }
  Check(volumes, "RegionId runs from 1 to Regions and each id's tets add up to its body's volume (1e-9 relative)");
}

double Volume(const odt::SurfaceMesh& s)
{
  return std::abs(odt::SignedVolume(s));
}

} // namespace

int main(int, char*[])
{
  using odt::test::AddComponent;
  using odt::test::GridCube;
  using odt::test::Icosphere;
  if (odttest::Reduced())
  {
    std::printf("reduced (ODT_TEST_REDUCED): every body, 3 of 20 iterations, a quarter of the interior points where the "
                "boundary is remeshed\n");
  }
  const odt::SurfaceMesh unitSphere = Icosphere(3, 1.0), cavity = Icosphere(2, 0.4);

  Body nested{ "nested spheres (radius 1 and a 0.4 cavity given facing outward)", {}, 1, {} };
  AddComponent(nested.surface, unitSphere);
  AddComponent(nested.surface, cavity);
  nested.regionVolumes = { Volume(unitSphere) - Volume(cavity) };
  RunKept(nested, 400);

  Body cubes{ "two disjoint cubes (the second inside out)", {}, 2, { 1.0, 1.0 } };
  AddComponent(cubes.surface, GridCube(2, 0.0, 1.0));
  AddComponent(cubes.surface, GridCube(2, 0.0, 1.0), odt::Vec3(1.5, 0.0, 0.25), true);
  RunKept(cubes, 300);

  Body holes{ "a cube with two cavities", {}, 1, { 8.0 - 0.216 - 0.125 } };
  AddComponent(holes.surface, GridCube(4, -1.0, 1.0));
  AddComponent(holes.surface, GridCube(2, -0.3, 0.3), odt::Vec3(-0.45, 0.1, 0.0));
  AddComponent(holes.surface, GridCube(2, -0.25, 0.25), odt::Vec3(0.5, -0.2, 0.3), true);
  RunKept(holes, 400);

  const odt::SurfaceMesh shell = Icosphere(2, 0.6), core = Icosphere(2, 0.25);
  Body island{ "a sphere inside a cavity inside a sphere", {}, 2, {} };
  AddComponent(island.surface, unitSphere);
  AddComponent(island.surface, shell, odt::Vec3::Zero(), true);
  AddComponent(island.surface, core);
  island.regionVolumes = { Volume(unitSphere) - Volume(shell), Volume(core) };
  RunKept(island, 400);

  std::printf("--- a cube with two cavities, default mode (boundary remeshed)\n");
  {
    vtkSmartPointer<vtkPolyData> surface = odttest::ToPolyData(holes.surface);
    vtkNew<odttest::MessageCatcher> catcher;
    vtkSmartPointer<vtkUnstructuredGrid> mesh = Mesh(surface, true, Points(400), catcher);
    Check(catcher->Errors.empty() && mesh->GetNumberOfCells() > 0, "a mesh, no error (" + catcher->Errors + ")");
    const odttest::MeshCheck c = odttest::CheckMesh(mesh, surface);
    const odttest::RemeshedBoundaryCheck b = odttest::CheckRemeshedBoundary(mesh, surface);
    std::printf("  %lld points, %lld tets, volume %.12f, boundary: %d components, farthest vertex %.3g from the "
                "input\n",
      static_cast<long long>(mesh->GetNumberOfPoints()), static_cast<long long>(mesh->GetNumberOfCells()), c.volume,
      b.components, b.maxDistance);
    Check(c.nonPositive == 0, "every tet has positive volume");
    Check(b.closedManifold && b.components == 3,
      "the boundary is closed, manifold, outward, free of self-intersections, in 3 components (" + b.problem + ")");
    Check(b.maxDistance <= 1e-12, "every boundary vertex is on the input surface (1e-12)");
    Check(std::abs(c.volume - holes.regionVolumes[0]) <= 1e-9 * holes.regionVolumes[0],
      "the volume is the cube's minus the cavities' (1e-9: flat faces, corners and edges kept)");
  }

  std::printf("--- a thin spherical shell (gap 1e-3 of the radius), default mode\n");
  {
    // The remesher cannot separate sheets closer than its edge length: the
    // remeshed spheres cross each other. The input triangles are kept, with
    // a warning, instead of no mesh. (No interior points: sampling inside so
    // thin a shell is not what this checks.)
    odt::SurfaceMesh thin;
    AddComponent(thin, Icosphere(2, 1.0));
    AddComponent(thin, Icosphere(2, 0.999), odt::Vec3::Zero(), true);
    vtkSmartPointer<vtkPolyData> surface = odttest::ToPolyData(thin);
    vtkNew<vtkODTMesher> mesher;
    mesher->SetInputData(surface);
    mesher->SetNumberOfInteriorPoints(0);
    mesher->SetNumberOfSurfacePoints(60);
    mesher->SliverPerturbationOff();
    vtkNew<odttest::MessageCatcher> catcher;
    mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
    mesher->AddObserver(vtkCommand::WarningEvent, catcher);
    mesher->Update();
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    const odttest::MeshCheck c = odttest::CheckMesh(mesh, surface);
    vtkDataArray* remeshed = mesh->GetFieldData()->GetArray("BoundaryRemeshed");
    const double expected = Volume(Icosphere(2, 1.0)) - Volume(Icosphere(2, 0.999));
    std::printf("  %lld tets, volume %.9f (expected %.9f)\n", static_cast<long long>(mesh->GetNumberOfCells()),
      c.volume, expected);
    Check(catcher->Errors.empty() && catcher->Warnings.find("the input triangles are kept") != std::string::npos,
      "no error; a warning that the remeshing failed and the input triangles are kept");
    Check(mesh->GetNumberOfCells() > 0 && c.nonPositive == 0 && c.boundaryIsInput && remeshed &&
        remeshed->GetTuple1(0) == 0.0,
      "a valid mesh bounded by the input triangles, BoundaryRemeshed = 0");
    Check(std::abs(c.volume - expected) <= 1e-9 * expected, "the shell's volume (1e-9 relative)");
  }

  // Crossing components are refused with SurfaceRepair Off (issue 26
  // changed the default: Auto meshes their union, checked below).
  std::printf("--- bad input: two spheres crossing each other\n");
  {
    odt::SurfaceMesh crossing;
    AddComponent(crossing, Icosphere(2, 1.0));
    AddComponent(crossing, Icosphere(2, 1.0), odt::Vec3(1.2, 0.1, 0.05));
    vtkSmartPointer<vtkPolyData> surface = odttest::ToPolyData(crossing);
    for (const bool remesh : { true, false })
    {
      vtkNew<odttest::MessageCatcher> catcher;
      vtkSmartPointer<vtkUnstructuredGrid> mesh =
        Mesh(surface, remesh, Points(100), catcher, vtkODTMesher::SURFACE_REPAIR_OFF);
      std::printf("  %s", catcher->Errors.c_str());
      Check(mesh->GetNumberOfCells() == 0 && mesh->GetNumberOfPoints() == 0 &&
          catcher->Errors.find("intersect each other") != std::string::npos,
        std::string(remesh ? "SurfaceRepair Off, default mode" : "SurfaceRepair Off, kept boundary") +
          ": an error saying the components intersect each other, and an empty output");
    }
    std::printf("--- two spheres crossing each other, SurfaceRepair Auto (the default): their union\n");
    vtkNew<odttest::MessageCatcher> catcher;
    vtkSmartPointer<vtkUnstructuredGrid> mesh = Mesh(surface, true, Points(100), catcher);
    const odttest::MeshCheck c = odttest::CheckMesh(mesh, surface);
    vtkDataArray* repairs = mesh->GetFieldData()->GetArray("IntersectionsResolved");
    std::printf("  %lld tets, volume %.4f; warnings: %s", static_cast<long long>(mesh->GetNumberOfCells()), c.volume,
      catcher->Warnings.c_str());
    Check(mesh->GetNumberOfCells() > 0 && c.nonPositive == 0, "Auto: a mesh of positive tetrahedra");
    Check(catcher->Warnings.find("wrapped") != std::string::npos ||
        catcher->Warnings.find("repaired") != std::string::npos,
      "Auto: a warning saying what the repair did");
    Check(repairs && repairs->GetTuple1(0) > 0, "Auto: IntersectionsResolved > 0 in the field data");
    // The union of two unit balls 1.2 apart (the icospheres' chords make it
    // about 3% smaller): lens volume pi (4 + d)(2 - d)^2 / 12.
    const double d = odt::Vec3(1.2, 0.1, 0.05).norm();
    const double balls = 2.0 * Volume(Icosphere(2, 1.0));
    const double lens = M_PI * (4.0 + d) * (2.0 - d) * (2.0 - d) / 12.0;
    std::printf("  union of the balls %.4f (two icospheres %.4f, less the lens %.4f)\n", balls - lens, balls, lens);
    Check(std::abs(c.volume - (balls - lens)) <= 0.05 * (balls - lens), "Auto: the volume of the union (5%)");
  }
  return odttest::Failures() == 0 ? 0 : 1;
}
