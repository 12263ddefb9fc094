// SPDX-License-Identifier: BSD-3-Clause
// DensityGradation (issue 29, item 2): the paper's Figure 8 density falls by
// 1e-9 from the centre of the cube to its faces, so the sizes it asks grow
// far faster than a mesh can follow. With the density as given (gradation 0)
// the remeshed boundary gets 49 vertices around a fine interior: a mean
// radius ratio of 0.845, 1719 tets outside [30°, 135°], 14.9° slivers. The
// default bound (0.4) raises the density where its sizes grow faster, so
// that neighbouring sizes differ by about 1.4 at most.
//
// Checked, on the README's graded example (cube.vtp, the Figure 8 grid, 4000
// interior points, seed 1, every other property at its default):
// - the count asked is kept (InteriorPoints 4000), DensityGraded is 1;
// - the boundary follows the graded density: at least 300 vertices (49
//   without the bound);
// - the gradation itself: for every mesh edge, the ratio of the mean edge
//   lengths at its two ends; the 99th percentile at most 1.5 (1 + g plus the
//   scatter of a tet mesh; measured 1.38, and 2.34 without the bound, which
//   the control run below must exceed);
// - the default quality targets: mean radius ratio >= 0.87, no tet below
//   20°, at most 1% of the tets outside [30°, 135°];
// and that a uniform density is untouched: the same mesh, point for point,
// with the bound and without it.
#include "odtVTKTestUtilities.h"
#include "vtkODTMesher.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <vector>

using odttest::Check;

namespace
{

/// The 99th percentile over the mesh's edges of max/min of the mean edge
/// length at the edge's two end points.
double NeighbourSizeRatio99(vtkUnstructuredGrid* mesh)
{
  const std::set<std::pair<vtkIdType, vtkIdType>> edges = odttest::UniqueEdges(mesh);
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  for (const auto& [a, b] : edges)
  {
    double pa[3], pb[3];
    mesh->GetPoint(a, pa);
    mesh->GetPoint(b, pb);
    const double l = std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb));
    sum[a] += l;
    sum[b] += l;
    ++count[a];
    ++count[b];
  }
  std::vector<double> ratio;
  ratio.reserve(edges.size());
  for (const auto& [a, b] : edges)
  {
    const double ma = sum[a] / count[a], mb = sum[b] / count[b];
    ratio.push_back(std::max(ma, mb) / std::min(ma, mb));
  }
  if (ratio.empty())
  {
    return 0.0;
  }
  const std::size_t k = static_cast<std::size_t>(0.99 * (ratio.size() - 1));
  std::nth_element(ratio.begin(), ratio.begin() + k, ratio.end());
  return ratio[k];
}

int BoundaryVertices(vtkUnstructuredGrid* mesh)
{
  vtkDataArray* flag = mesh->GetPointData()->GetArray("BoundaryPoint");
  int n = 0;
  for (vtkIdType i = 0; flag && i < flag->GetNumberOfTuples(); ++i)
  {
    n += flag->GetTuple1(i) != 0.0 ? 1 : 0;
  }
  return n;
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
  vtkSmartPointer<vtkPolyData> cube = odttest::ReadSurface(data + "/cube.vtp");
  vtkNew<vtkXMLImageDataReader> density;
  density->SetFileName((data + "/cube_fig8_density.vti").c_str());
  // Reduced (the sanitizer tier): the same code paths on 1500 points with
  // local L-BFGS only; the quality targets are those of the full run and
  // are checked only there.
  const bool reduced = odttest::Reduced();
  const int points = reduced ? 1500 : 4000;
  if (reduced)
  {
    std::printf("reduced (ODT_TEST_REDUCED): %d of 4000 interior points, L-BFGS only, no quality targets\n", points);
  }

  std::printf("--- Figure 8 density, %d interior points, DensityGradation at its default\n", points);
  vtkNew<vtkODTMesher> graded;
  graded->SetInputData(cube);
  graded->SetInputConnection(1, density->GetOutputPort());
  graded->SetNumberOfInteriorPoints(points);
  graded->SetRandomSeed(1);
  if (reduced)
  {
    graded->SetOptimizerToLBFGS();
    graded->SetMaxIterations(40);
  }
  Check(graded->GetDensityGradation() == 0.4, "DensityGradation defaults to 0.4");
  graded->Update();
  vtkUnstructuredGrid* mesh = graded->GetOutput();
  Check(mesh->GetNumberOfCells() > 0, "the graded cube meshes");
  if (odttest::Failures())
  {
    return 1;
  }
  const double ratio = NeighbourSizeRatio99(mesh);
  const int boundary = BoundaryVertices(mesh);
  const double tets = static_cast<double>(mesh->GetNumberOfCells());
  std::printf("boundary %d vertices; neighbour size ratio p99 %.3f; mean radius ratio %.4f; dihedral %.2f-%.2f; "
              "%g tets outside the targets of %g\n",
    boundary, ratio, odttest::FieldValue(mesh, "MeanRadiusRatio"), odttest::FieldValue(mesh, "MinDihedralAngle"), odttest::FieldValue(mesh, "MaxDihedralAngle"),
    odttest::FieldValue(mesh, "TetsOutsideDihedralTargets"), tets);
  Check(odttest::FieldValue(mesh, "InteriorPoints") == points, "the count asked is kept");
  Check(odttest::FieldValue(mesh, "DensityGraded") == 1.0, "DensityGraded is 1: the bound raised the density");
  Check(boundary >= (reduced ? 150 : 300), "the remeshed boundary follows the graded density (49 vertices without)");
  Check(ratio <= 1.5, "neighbouring sizes differ by at most 1.5 (99th percentile over the edges)");
  if (!reduced)
  {
    Check(odttest::FieldValue(mesh, "MeanRadiusRatio") >= 0.87, "mean radius ratio >= 0.87");
    Check(odttest::FieldValue(mesh, "MinDihedralAngle") >= 20.0, "no tet below 20°");
    Check(odttest::FieldValue(mesh, "TetsOutsideDihedralTargets") <= 0.01 * tets, "at most 1% of the tets outside [30°, 135°]");
  }

  // The control: the density as given. A quick run (local L-BFGS, few
  // iterations, no improvement): the sizes come from the density and the
  // remesher, which run in full.
  std::printf("--- the same, DensityGradation 0 (the density as given), quick optimisation\n");
  vtkNew<vtkODTMesher> given;
  given->SetInputData(cube);
  given->SetInputConnection(1, density->GetOutputPort());
  given->SetNumberOfInteriorPoints(points);
  given->SetRandomSeed(1);
  given->SetDensityGradation(0.0);
  given->SetOptimizerToLBFGS();
  given->SetMaxIterations(20);
  given->QualityImprovementOff();
  given->SliverPerturbationOff();
  given->Update();
  vtkUnstructuredGrid* control = given->GetOutput();
  const double controlRatio = NeighbourSizeRatio99(control);
  std::printf("boundary %d vertices; neighbour size ratio p99 %.3f\n", BoundaryVertices(control), controlRatio);
  Check(odttest::FieldValue(control, "DensityGraded") == 0.0, "DensityGraded is 0 with the bound off");
  Check(BoundaryVertices(control) < 100, "without the bound the boundary is coarse (the failure the bound fixes)");
  Check(controlRatio > 1.5, "without the bound neighbouring sizes differ by more than 1.5");

  // A uniform density has nothing to grade: the same mesh, bit for bit.
  std::printf("--- uniform density: the same mesh with and without the bound\n");
  vtkSmartPointer<vtkPolyData> coarse = odttest::ReadSurface(data + "/cube_coarse.vtp");
  vtkSmartPointer<vtkUnstructuredGrid> meshes[2];
  for (int run = 0; run < 2; ++run)
  {
    vtkNew<vtkODTMesher> uniform;
    uniform->SetInputData(coarse);
    uniform->SetNumberOfInteriorPoints(300);
    uniform->SetOptimizerToLBFGS();
    uniform->SetMaxIterations(30);
    uniform->SetDensityGradation(run == 0 ? 0.0 : 0.4);
    uniform->Update();
    meshes[run] = uniform->GetOutput();
  }
  bool same = meshes[0]->GetNumberOfPoints() == meshes[1]->GetNumberOfPoints() &&
    meshes[0]->GetNumberOfCells() == meshes[1]->GetNumberOfCells() && meshes[0]->GetNumberOfPoints() > 0;
  for (vtkIdType i = 0; same && i < meshes[0]->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    meshes[0]->GetPoint(i, a);
    meshes[1]->GetPoint(i, b);
    same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
  Check(same, "uniform density: the same points, bit for bit, with DensityGradation 0 and 0.4");
  Check(odttest::FieldValue(meshes[1], "DensityGraded") == 0.0, "uniform density: DensityGraded is 0");
  return odttest::Failures() == 0 ? 0 : 1;
}
