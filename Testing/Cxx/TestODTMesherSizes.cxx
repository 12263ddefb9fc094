// SPDX-License-Identifier: BSD-3-Clause
// Absolute sizes (issue 12, odtSizeControl.h): TargetEdgeLength instead of
// NumberOfInteriorPoints, MaximumEdgeLength as a cap.
//  - uniform density: the mean edge length of the mesh (all edges) is the
//    target within 5%, at two targets; the target is in the input's units
//    (the cube scaled by 1000 with the target scaled by 1000 gets the same
//    interior point count);
//  - graded (the Figure 8 density) with a cap: every edge's length against
//    the prediction h = h0·(ρ/ρ_max)^(-1/5), capped: mean ratio within 10%;
//    where the cap holds, the mean edge length is the cap within 10%;
//  - a cap that needs more points than NumberOfInteriorPoints raises the
//    count, with a warning.
#include "odtVTKTestUtilities.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkODTMesher.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkXMLImageDataReader.h"

#include <cmath>
#include <set>

using odttest::Check;

namespace
{

struct Edges
{
  std::vector<double> length;
  std::vector<double> density; ///< geometric mean of the ends' Density
};

Edges MeshEdges(vtkUnstructuredGrid* mesh)
{
  vtkDataArray* rho = mesh->GetPointData()->GetArray("Density");
  Edges e;
  for (const auto& [a, b] : odttest::UniqueEdges(mesh))
  {
    double p[3], q[3];
    mesh->GetPoint(a, p);
    mesh->GetPoint(b, q);
    e.length.push_back(std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
    e.density.push_back(rho ? std::sqrt(rho->GetTuple1(a) * rho->GetTuple1(b)) : 1.0);
  }
  return e;
}

double Mean(const std::vector<double>& v)
{
  double s = 0.0;
  for (const double x : v)
  {
    s += x;
  }
  return v.empty() ? 0.0 : s / v.size();
}

vtkSmartPointer<vtkUnstructuredGrid> Mesh(vtkPolyData* surface, vtkAlgorithmOutput* density, double target,
  double cap, int points, std::string* warnings = nullptr)
{
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  if (density)
  {
    mesher->SetInputConnection(1, density);
  }
  mesher->SetTargetEdgeLength(target);
  mesher->SetMaximumEdgeLength(cap);
  mesher->SetNumberOfInteriorPoints(points);
  mesher->SetOptimizerToLBFGS();
  mesher->SetMaxIterations(60);
  mesher->SetRandomSeed(1);
  vtkNew<odttest::MessageCatcher> catcher;
  mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  mesher->AddObserver(vtkCommand::WarningEvent, catcher);
  mesher->Update();
  Check(catcher->Errors.empty(), "no error (" + catcher->Errors + ")");
  if (warnings)
  {
    *warnings = catcher->Warnings;
  }
  vtkSmartPointer<vtkUnstructuredGrid> out = mesher->GetOutput();
  return out;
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
  vtkSmartPointer<vtkPolyData> cube = odttest::ReadSurface(data + "/cube_coarse.vtp");

  int countAt025 = 0;
  for (const double target : { 0.25, 0.18 })
  {
    std::printf("--- uniform cube (side 2), TargetEdgeLength %.2f (NumberOfInteriorPoints 10 is ignored)\n", target);
    vtkSmartPointer<vtkUnstructuredGrid> mesh = Mesh(cube, nullptr, target, 0.0, 10);
    const Edges e = MeshEdges(mesh);
    const double mean = Mean(e.length);
    std::printf("  %lld points (%g interior), mean edge length %.4f, target %.4f (ratio %.3f)\n",
      static_cast<long long>(mesh->GetNumberOfPoints()), odttest::FieldValue(mesh, "InteriorPoints", -1.0), mean, target, mean / target);
    Check(std::abs(mean / target - 1.0) <= 0.05, "the mean edge length is the target within 5%");
    Check(std::abs(odttest::FieldValue(mesh, "TargetEdgeLength", -1.0) - target) <= 1e-12 * target,
      "field data TargetEdgeLength is the target");
    countAt025 = target == 0.25 ? static_cast<int>(odttest::FieldValue(mesh, "InteriorPoints", -1.0)) : countAt025;
  }

  std::printf("--- the same cube scaled by 1000, TargetEdgeLength 250\n");
  {
    vtkNew<vtkTransform> scale;
    scale->Scale(1000.0, 1000.0, 1000.0);
    vtkNew<vtkTransformPolyDataFilter> scaled;
    scaled->SetInputData(cube);
    scaled->SetTransform(scale);
    scaled->Update();
    vtkSmartPointer<vtkUnstructuredGrid> mesh = Mesh(scaled->GetOutput(), nullptr, 250.0, 0.0, 10);
    const double mean = Mean(MeshEdges(mesh).length);
    std::printf("  %g interior points (%d at side 2, target 0.25), mean edge length %.2f\n",
      odttest::FieldValue(mesh, "InteriorPoints", -1.0), countAt025, mean);
    Check(static_cast<int>(odttest::FieldValue(mesh, "InteriorPoints", -1.0)) == countAt025,
      "TargetEdgeLength is in the input's units: the same interior point count");
  }

  std::printf("--- Figure 8 density, TargetEdgeLength 0.1, MaximumEdgeLength 0.3\n");
  {
    vtkNew<vtkXMLImageDataReader> fig8;
    fig8->SetFileName((data + "/cube_fig8_density.vti").c_str());
    const double h0 = 0.1, cap = 0.3;
    vtkSmartPointer<vtkUnstructuredGrid> mesh = Mesh(cube, fig8->GetOutputPort(), h0, cap, 10);
    const Edges e = MeshEdges(mesh);
    double rhoMax = 0.0, rhoMin = VTK_DOUBLE_MAX;
    vtkDataArray* rho = mesh->GetPointData()->GetArray("Density");
    for (vtkIdType i = 0; rho && i < rho->GetNumberOfTuples(); ++i)
    {
      rhoMax = std::max(rhoMax, rho->GetTuple1(i));
      rhoMin = std::min(rhoMin, rho->GetTuple1(i));
    }
    std::vector<double> ratio, capped;
    for (std::size_t k = 0; k < e.length.size(); ++k)
    {
      // Density is ρ after the cap's floor: h = h0·(ρ/ρ_max)^(-1/5) covers both.
      ratio.push_back(e.length[k] / (h0 * std::pow(e.density[k] / rhoMax, -0.2)));
      if (e.density[k] <= rhoMin * (1.0 + 1e-9))
      {
        capped.push_back(e.length[k]);
      }
    }
    std::printf("  %lld points (%g interior), Density %.4g .. %.4g; mean measured/predicted edge %.3f; %zu edges at "
                "the cap, mean %.4f (cap %.2f)\n",
      static_cast<long long>(mesh->GetNumberOfPoints()), odttest::FieldValue(mesh, "InteriorPoints", -1.0), rhoMin, rhoMax, Mean(ratio),
      capped.size(), Mean(capped), cap);
    Check(std::abs(Mean(ratio) - 1.0) <= 0.10,
      "edge lengths follow h0·(ρ/ρ_max)^(-1/5) with the cap: mean ratio within 10%");
    Check(!capped.empty() && std::abs(Mean(capped) / cap - 1.0) <= 0.10,
      "where the density is low the cap holds: mean edge length there is the cap within 10%");
  }

  std::printf("--- a cap that needs more points than asked\n");
  {
    std::string warnings;
    vtkSmartPointer<vtkUnstructuredGrid> mesh = Mesh(cube, nullptr, 0.0, 0.3, 50, &warnings);
    std::printf("  %g interior points; %s", odttest::FieldValue(mesh, "InteriorPoints", -1.0), warnings.c_str());
    Check(odttest::FieldValue(mesh, "InteriorPoints", -1.0) > 50 && warnings.find("maximum edge length needs") != std::string::npos,
      "NumberOfInteriorPoints 50 with MaximumEdgeLength 0.3: the count is raised, with a warning");
    const double mean = Mean(MeshEdges(mesh).length);
    Check(mean <= 0.3 * 1.05, "the mean edge length is at most the cap (5%)");
  }
  return odttest::Failures() == 0 ? 0 : 1;
}
