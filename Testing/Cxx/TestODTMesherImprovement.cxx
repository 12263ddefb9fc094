// SPDX-License-Identifier: BSD-3-Clause
// vtkODTMesher's QualityImprovement (odtImproveMesh.h) through VTK:
//  - kept boundary (Data/cube_coarse.vtp): the output is valid (positive
//    tets, the input triangles as its boundary, the input vertices first and
//    unmoved), its dihedral range is in the targets where the stage got
//    there and far better than without it, the quality arrays and the field
//    data describe the final mesh (dihedral angles recomputed, ODTEnergy
//    recomputed from the output, Delaunay 0 with and 1 without), the run is
//    deterministic;
//  - remeshed boundary with sliding (Data/cad_cylinder.vtp): every boundary
//    vertex still lies on the input surface, the volume is that of the run
//    without sliding, no sliver is left (free or locked: issue 12's
//    "sliver-free" and "no locked sliver" with a remeshed boundary).
#include "odtVTKTestUtilities.h"

#include "odtEnergy.h"
#include "odtGeometry.h"

#include "vtkFieldData.h"
#include "vtkODTMesher.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdio>
#include <vector>

using odttest::Check;

namespace
{

vtkSmartPointer<vtkUnstructuredGrid> Mesh(vtkPolyData* surface, bool improve, bool remesh, bool sliding, int points)
{
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetNumberOfInteriorPoints(points);
  mesher->SetOptimizerToLBFGS();
  mesher->SetMaxIterations(60);
  mesher->SetRandomSeed(7);
  mesher->SetQualityImprovement(improve);
  mesher->SetRemeshBoundary(remesh);
  mesher->SetBoundaryVertexSliding(sliding);
  vtkNew<odttest::MessageCatcher> catcher;
  mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  mesher->AddObserver(vtkCommand::WarningEvent, catcher);
  mesher->Update();
  Check(catcher->Errors.empty() && catcher->Warnings.empty(),
    "no error or warning (" + catcher->Errors + catcher->Warnings + ")");
  vtkSmartPointer<vtkUnstructuredGrid> out = mesher->GetOutput();
  return out;
}

/// The ODT energy of the output in its own coordinates for ρ ≡ 1 (the
/// energy is homogeneous of degree 5 in length, as ODTEnergy's units).
double UniformEnergy(vtkUnstructuredGrid* mesh)
{
  std::vector<odt::Vec3> x(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, x[i].data());
  }
  std::vector<odt::Tetrahedron> tets(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    tets[c] = { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]),
      static_cast<int>(ids[3]) };
  }
  return odt::MeshEnergy(x, tets, std::vector<double>(x.size(), 1.0));
}

void TestKeptBoundary(const std::string& data)
{
  std::printf("--- cube_coarse.vtp, the input triangles kept\n");
  vtkSmartPointer<vtkPolyData> surface = odttest::ReadSurface(data + "/cube_coarse.vtp");
  vtkSmartPointer<vtkUnstructuredGrid> off = Mesh(surface, false, false, false, 500);
  vtkSmartPointer<vtkUnstructuredGrid> on = Mesh(surface, true, false, false, 500);
  for (vtkUnstructuredGrid* mesh : { off.Get(), on.Get() })
  {
    const odttest::MeshCheck c = odttest::CheckMesh(mesh, surface);
    const bool improved = mesh == on.Get();
    const std::string label = improved ? "improved: " : "not improved: ";
    std::printf("  %s%lld points, %lld tets, dihedral %.2f-%.2f, %g tets outside [30, 135], Delaunay %g, %g "
                "operations\n",
      label.c_str(), static_cast<long long>(mesh->GetNumberOfPoints()),
      static_cast<long long>(mesh->GetNumberOfCells()), odttest::FieldValue(mesh, "MinDihedralAngle"),
      odttest::FieldValue(mesh, "MaxDihedralAngle"), odttest::FieldValue(mesh, "TetsOutsideDihedralTargets"), odttest::FieldValue(mesh, "Delaunay"),
      odttest::FieldValue(mesh, "ImprovementOperations"));
    Check(c.nonTetra == 0 && c.nonPositive == 0, label + "tetrahedra only, all positive");
    Check(c.boundaryIsInput && c.movedInputVertices == 0,
      label + "the boundary faces are the input triangles, the input vertices first and unmoved");
    Check(std::abs(c.volume - 8.0) <= 1e-9 * 8.0, label + "the volume is 8 (rel. 1e-9)");
    Check(odttest::FieldValue(mesh, "Delaunay") == (improved ? 0.0 : 1.0), label + "field data Delaunay");
    const double energy = UniformEnergy(mesh);
    Check(std::abs(energy - odttest::FieldValue(mesh, "ODTEnergy")) <= 1e-10 * energy,
      label + "ODTEnergy is the energy of the output mesh (rel. 1e-10)");
    // The dihedral arrays against an independent computation on the output.
    const odttest::DihedralArrayCheck d = odttest::CheckDihedralArrays(mesh);
    Check(d.error < 1e-6 && std::abs(d.lo - odttest::FieldValue(mesh, "MinDihedralAngle")) < 1e-6 &&
        std::abs(d.hi - odttest::FieldValue(mesh, "MaxDihedralAngle")) < 1e-6,
      label + "the dihedral arrays and their summary describe the output (1e-6 degrees)");
  }
  Check(odttest::FieldValue(on, "MinDihedralAngle") >= odttest::FieldValue(off, "MinDihedralAngle") + 10.0 &&
      odttest::FieldValue(on, "MaxDihedralAngle") <= odttest::FieldValue(off, "MaxDihedralAngle") - 10.0,
    "the improvement moves both ends of the dihedral range in by more than 10°");
  Check(odttest::FieldValue(on, "TetsOutsideDihedralTargets") * 5 < odttest::FieldValue(off, "TetsOutsideDihedralTargets"),
    "the improvement leaves less than a fifth of the tets outside [30°, 135°]");
  Check(odttest::FieldValue(on, "MeanRadiusRatio") >= odttest::FieldValue(off, "MeanRadiusRatio") - 0.01,
    "the mean radius ratio stays within 0.01 of the optimiser's");
  Check(on->GetNumberOfPoints() ==
      off->GetNumberOfPoints() + odttest::FieldValue(on, "InsertedPoints") - odttest::FieldValue(on, "RemovedPoints"),
    "InsertedPoints and RemovedPoints account for the change in the point count");
  vtkSmartPointer<vtkUnstructuredGrid> again = Mesh(surface, true, false, false, 500);
  bool same = again->GetNumberOfPoints() == on->GetNumberOfPoints() &&
    again->GetNumberOfCells() == on->GetNumberOfCells();
  for (vtkIdType i = 0; same && i < on->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    on->GetPoint(i, a);
    again->GetPoint(i, b);
    same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
  Check(same, "the same settings give the same improved mesh, bit for bit");
}

/// Distance from p to the closest triangle of the surface (brute force).
double DistanceToSurface(vtkPolyData* surface, const odt::Vec3& p)
{
  double best = 1e300;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    surface->GetCellPoints(c, n, ids);
    odt::Vec3 v[3];
    for (int k = 0; k < 3; ++k)
    {
      surface->GetPoint(ids[k], v[k].data());
    }
    best = std::min(best, (odt::ClosestPointOnTriangle(p, v[0], v[1], v[2]) - p).norm());
  }
  return best;
}

void TestRemeshedBoundary(const std::string& data)
{
  std::printf("--- cad_cylinder.vtp, the boundary remeshed, sliding on and off\n");
  vtkSmartPointer<vtkPolyData> surface = odttest::ReadSurface(data + "/cad_cylinder.vtp");
  vtkSmartPointer<vtkUnstructuredGrid> fixed = Mesh(surface, true, true, false, 800);
  vtkSmartPointer<vtkUnstructuredGrid> sliding = Mesh(surface, true, true, true, 800);
  const double volumes[2] = { odttest::CheckMesh(fixed, surface).volume, odttest::CheckMesh(sliding, surface).volume };
  vtkDataArray* flag = sliding->GetPointData()->GetArray("BoundaryPoint");
  double farthest = 0.0;
  int boundaryPoints = 0;
  for (vtkIdType i = 0; flag && i < sliding->GetNumberOfPoints(); ++i)
  {
    if (flag->GetTuple1(i) == 1)
    {
      odt::Vec3 p;
      sliding->GetPoint(i, p.data());
      farthest = std::max(farthest, DistanceToSurface(surface, p));
      ++boundaryPoints;
    }
  }
  for (vtkUnstructuredGrid* mesh : { fixed.Get(), sliding.Get() })
  {
    std::printf("  sliding %s: %lld points, dihedral %.2f-%.2f, mean radius ratio %.4f, %g below the sliver bound "
                "(%g locked), %g outside [30, 135]\n",
      mesh == sliding.Get() ? "on" : "off", static_cast<long long>(mesh->GetNumberOfPoints()),
      odttest::FieldValue(mesh, "MinDihedralAngle"), odttest::FieldValue(mesh, "MaxDihedralAngle"), odttest::FieldValue(mesh, "MeanRadiusRatio"),
      odttest::FieldValue(mesh, "SliversBelowBound"), odttest::FieldValue(mesh, "LockedSlivers"), odttest::FieldValue(mesh, "TetsOutsideDihedralTargets"));
  }
  std::printf("  %d boundary points, farthest from the input surface %.3e; volumes %.15f and %.15f\n",
    boundaryPoints, farthest, volumes[0], volumes[1]);
  vtkDataArray* range = sliding->GetCellData()->GetArray("Volume");
  double v[2] = { 0, 0 };
  range->GetRange(v);
  Check(v[0] > 0.0, "sliding: every tet has positive volume");
  Check(boundaryPoints > 0 && farthest < 1e-9, "sliding: every boundary vertex is still on the input surface (1e-9)");
  Check(std::abs(volumes[1] - volumes[0]) <= 1e-9 * volumes[0],
    "sliding keeps the volume of the remeshed boundary (rel. 1e-9)");
  for (vtkUnstructuredGrid* mesh : { fixed.Get(), sliding.Get() })
  {
    Check(odttest::FieldValue(mesh, "SliversBelowBound") == 0 && odttest::FieldValue(mesh, "LockedSlivers") == 0,
      std::string("remeshed, sliding ") + (mesh == sliding.Get() ? "on" : "off") +
        ": no tet below the sliver bound, free or locked");
  }
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Data";
  TestKeptBoundary(data);
  TestRemeshedBoundary(data);
  return odttest::Failures() == 0 ? 0 : 1;
}
