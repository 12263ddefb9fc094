// SPDX-License-Identifier: BSD-3-Clause
// Sliver perturbation (issue: sliver-free meshes with dihedral bounds), on the
// paper's cube (9009 vertices, uniform density) and on the Figure 8 graded
// cube (on the coarse cube boundary: a boundary as fine as the peak of the
// density everywhere leaves wedges between its small triangles and the large
// interior tets that no move of a free vertex removes; the paper remeshes
// the boundary with the density first):
//  - with a 15° bound, no tet with a free vertex has a dihedral angle below
//    15°; the mesh is valid (positive volumes, boundary faces = the input
//    triangles, volume preserved, boundary vertices unmoved);
//  - the output is the constrained Delaunay triangulation of its vertices
//    (TetGen on the output points gives the same tets, up to co-spherical
//    ties; see odtDelaunayCheck.h);
//  - the Sliver array and the field-data summary agree with the cells;
//  - with perturbation off, the output is the optimiser's (ODTEnergy =
//    OptimizerEnergy), and it is where the perturbation starts from.
#include "odtVTKTestUtilities.h"
#include "vtkFieldData.h"
#include "vtkODTMesher.h"
#include "vtkXMLImageDataReader.h"

#include "odtDelaunayCheck.h"

using odttest::Check;

namespace
{

/// TetGen's CDT of the output points, as sorted vertex quadruples, equals the
/// output's tets.
bool IsConstrainedDelaunay(vtkUnstructuredGrid* mesh, vtkPolyData* surface)
{
  std::vector<odt::Vec3> points(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    points[i] = odt::Vec3(p[0], p[1], p[2]);
  }
  std::vector<odt::Triangle> triangles;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    surface->GetCellPoints(c, n, ids);
    triangles.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  std::vector<odt::Tetrahedron> tets;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    tets.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]),
      static_cast<int>(ids[3]) });
  }
  // TetGen's CDT of the same points, up to co-spherical ties (the cube's
  // boundary squares have four concyclic corners) and, where TetGen's own
  // output is not constrained Delaunay, no less Delaunay (odtDelaunayCheck.h).
  std::string why;
  const odt::CDTAgreement agreement =
    odt::CompareWithTetGen(points, tets, triangles, static_cast<int>(surface->GetNumberOfPoints()), &why);
  std::printf("compared with TetGen's CDT of the same points: %s%s%s\n", odt::ToString(agreement),
    why.empty() ? "" : "; ", why.c_str());
  return agreement != odt::CDTAgreement::Different;
}

void Run(const std::string& label, vtkPolyData* surface, vtkAlgorithmOutput* density, int points)
{
  std::printf("--- %s\n", label.c_str());
  const auto mesh = [&](bool perturb) {
    vtkNew<vtkODTMesher> mesher;
    mesher->SetInputData(surface);
    if (density)
    {
      mesher->SetInputConnection(1, density);
    }
    mesher->SetNumberOfInteriorPoints(points);
    mesher->SetOptimizerToLBFGS(); // the post-process does not depend on the optimiser
    if (odttest::Reduced())
    {
      mesher->SetMaxIterations(20); // reduced: the perturbation starts from a less optimised mesh
    }
    mesher->RemeshBoundaryOff();   // the raw boundaries whose slivers are counted
    // The paper's density as given (its sliver experiments): the bound on
    // its gradation (DensityGradation, on by default) changes the graded
    // mesh the post-process starts from (measured with it: one free tet
    // left at 14.26° on the coarse cube's 12 kept triangles).
    mesher->SetDensityGradation(0.0);
    mesher->SetRandomSeed(4);
    mesher->SetSliverPerturbation(perturb);
    mesher->SetSliverAngleBound(15.0);
    mesher->QualityImprovementOff(); // the perturbation's own output (the improvement: TestODTMesherImprovement)
    mesher->Update();
    vtkSmartPointer<vtkUnstructuredGrid> out = mesher->GetOutput();
    return out;
  };
  vtkSmartPointer<vtkUnstructuredGrid> off = mesh(false), on = mesh(true);
  vtkDataArray* angle = on->GetCellData()->GetArray("MinDihedralAngle");
  vtkDataArray* flag = on->GetCellData()->GetArray("Sliver");
  vtkDataArray* boundary = on->GetPointData()->GetArray("BoundaryPoint");
  int freeBelow = 0, below = 0, flagged = 0, locked = 0;
  double worstFree = 180.0;
  for (vtkIdType c = 0; c < on->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    on->GetCellPoints(c, n, ids);
    bool hasFree = false;
    for (int k = 0; k < 4; ++k)
    {
      hasFree = hasFree || boundary->GetTuple1(ids[k]) == 0;
    }
    const double a = angle->GetTuple1(c);
    below += a < 15.0;
    freeBelow += hasFree && a < 15.0;
    locked += !hasFree && a < 15.0;
    flagged += flag->GetTuple1(c) == 1;
    if (hasFree)
    {
      worstFree = std::min(worstFree, a);
    }
  }
  std::printf("off: min dihedral %.2f, %g below 15°; on: min dihedral %.2f (with a free vertex %.2f), max %.2f, "
              "%d below 15° (%d locked), mean radius ratio %.4f -> %.4f\n",
    odttest::FieldValue(off, "MinDihedralAngle"), odttest::FieldValue(off, "SliversBelowBound"), odttest::FieldValue(on, "MinDihedralAngle"), worstFree,
    odttest::FieldValue(on, "MaxDihedralAngle"), below, locked, odttest::FieldValue(off, "MeanRadiusRatio"), odttest::FieldValue(on, "MeanRadiusRatio"));
  Check(freeBelow == 0, label + ": no tet with a free vertex has a dihedral angle below 15°");
  Check(flagged == below && odttest::FieldValue(on, "SliversBelowBound") == below && odttest::FieldValue(on, "LockedSlivers") == locked,
    label + ": the Sliver array, SliversBelowBound and LockedSlivers agree with the cells");
  const odttest::MeshCheck c = odttest::CheckMesh(on, surface);
  const double enclosed = odttest::EnclosedVolume(surface);
  Check(c.nonPositive == 0 && c.nonTetra == 0, label + ": every tet has positive volume");
  Check(c.boundaryIsInput, label + ": the boundary faces are exactly the input triangles");
  Check(std::abs(c.volume - enclosed) <= 1e-9 * enclosed, label + ": the volume is preserved");
  Check(c.movedInputVertices == 0, label + ": no boundary vertex moved");
  Check(IsConstrainedDelaunay(on, surface), label + ": the output is the CDT of its vertices");
  Check(odttest::FieldValue(off, "ODTEnergy") == odttest::FieldValue(off, "OptimizerEnergy"),
    label + ": with perturbation off the output is the optimiser's");
  Check(odttest::FieldValue(on, "OptimizerEnergy") == odttest::FieldValue(off, "ODTEnergy"),
    label + ": the perturbation starts from the optimiser's output");
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  const std::string data = argv[1];
  // Reduced (the sanitizer tier): fewer vertices and optimiser iterations,
  // the same checks.
  const bool reduced = odttest::Reduced();
  const int cubeVertices = reduced ? 4000 : 9009, gradedVertices = reduced ? 2000 : 4000;
  if (reduced)
  {
    std::printf("reduced (ODT_TEST_REDUCED): %d of 9009 and %d of 4000 vertices, 20 optimiser iterations\n",
      cubeVertices, gradedVertices);
  }
  vtkSmartPointer<vtkPolyData> cube = odttest::ReadSurface(data + "/cube.vtp");
  Run("cube, " + std::to_string(cubeVertices) + " vertices, uniform", cube, nullptr,
    cubeVertices - static_cast<int>(cube->GetNumberOfPoints()));
  vtkSmartPointer<vtkPolyData> coarse = odttest::ReadSurface(data + "/cube_coarse.vtp");
  vtkNew<vtkXMLImageDataReader> density;
  density->SetFileName((data + "/cube_fig8_density.vti").c_str());
  Run("coarse cube, Figure 8 density, " + std::to_string(gradedVertices) + " vertices", coarse,
    density->GetOutputPort(), gradedVertices - static_cast<int>(coarse->GetNumberOfPoints()));
  return odttest::Failures() == 0 ? 0 : 1;
}
