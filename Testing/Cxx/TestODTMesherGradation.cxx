// SPDX-License-Identifier: BSD-3-Clause
// Gradation: on the paper's Figure 8 density (a Gaussian peak at the centre of
// the cube), the edges are shorter where ρ is high, following the ODT theory
// h ∝ ρ^(-1/5) (ODT equidistributes ∫ρ^(3/5) over the tets). Local L-BFGS (the
// optimiser the gradation comes from; GlobalODT only refines it).
//
// Measured on interior edges only (both end points free: the boundary is a
// uniform grid that does not follow ρ), bucketed by ρ at the edge midpoint
// (mean of the end points' Density). The high bucket is ρ > 0.3 (the peak),
// the low bucket 0.01 < ρ < 0.05 (the flanks, away from the floor). The
// measured ratio of mean lengths is compared with (ρ̄_low/ρ̄_high)^(1/5) and
// must agree within 20%; the fitted slope of log h against log ρ over all
// interior edges must be within [-0.3, -0.1] (theory -0.2).
#include "odtVTKTestUtilities.h"
#include "vtkODTMesher.h"
#include "vtkMath.h"
#include "vtkXMLImageDataReader.h"

#include <vector>

using odttest::Check;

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
  // Reduced (the sanitizer tier): fewer points and iterations, the same
  // measurements and thresholds.
  const bool reduced = odttest::Reduced();
  const int points = reduced ? 1500 : 4000, iterations = reduced ? 50 : 150;
  if (reduced)
  {
    std::printf("reduced (ODT_TEST_REDUCED): %d of 4000 interior points, %d of 150 iterations\n", points, iterations);
  }
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(cube);
  mesher->SetInputConnection(1, density->GetOutputPort());
  mesher->SetNumberOfInteriorPoints(points);
  mesher->RemeshBoundaryOff(); // the slope is measured against the uniform input boundary
  // ODT's own h ∝ ρ^(-1/5) for the density as given (DensityGradation
  // would raise it where it falls fast: TestODTMesherDensityGradation).
  mesher->SetDensityGradation(0.0);
  mesher->SetOptimizerToLBFGS();
  mesher->SetMaxIterations(iterations);
  mesher->SetRandomSeed(1);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  vtkDataArray* rho = mesh->GetPointData()->GetArray("Density");
  vtkDataArray* boundary = mesh->GetPointData()->GetArray("BoundaryPoint");
  Check(mesh->GetNumberOfCells() > 0 && rho && boundary, "the graded cube meshes");
  if (odttest::Failures())
  {
    return 1;
  }
  const std::set<std::pair<vtkIdType, vtkIdType>> edges = odttest::UniqueEdges(mesh);
  double sumHigh = 0, sumLow = 0, rhoHigh = 0, rhoLow = 0;
  int nHigh = 0, nLow = 0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto& [a, b] : edges)
  {
    if (boundary->GetTuple1(a) || boundary->GetTuple1(b))
    {
      continue;
    }
    double pa[3], pb[3];
    mesh->GetPoint(a, pa);
    mesh->GetPoint(b, pb);
    const double h = std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb));
    const double r = 0.5 * (rho->GetTuple1(a) + rho->GetTuple1(b));
    if (r > 0.3)
    {
      sumHigh += h;
      rhoHigh += r;
      ++nHigh;
    }
    else if (r > 0.01 && r < 0.05)
    {
      sumLow += h;
      rhoLow += r;
      ++nLow;
    }
    if (r > 1e-3)
    {
      const double x = std::log(r), y = std::log(h);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++n;
    }
  }
  const double hHigh = sumHigh / nHigh, hLow = sumLow / nLow;
  const double measured = hLow / hHigh;
  const double predicted = std::pow((rhoHigh / nHigh) / (rhoLow / nLow), 0.2);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("high density: %d edges, mean rho %.3f, mean length %.4f\n", nHigh, rhoHigh / nHigh, hHigh);
  std::printf("low density:  %d edges, mean rho %.3f, mean length %.4f\n", nLow, rhoLow / nLow, hLow);
  std::printf("length ratio low/high: measured %.3f, predicted (rho ratio)^(1/5) %.3f\n", measured, predicted);
  std::printf("slope of log(edge length) against log(rho): %.3f (theory -0.2), %d edges\n", slope, n);
  Check(nHigh > 100 && nLow > 100, "both density buckets have edges");
  Check(std::abs(measured / predicted - 1.0) < 0.2, "edge length ratio follows rho^(-1/5) within 20%");
  Check(slope > -0.3 && slope < -0.1, "fitted slope of log h against log rho in [-0.3, -0.1]");
  return odttest::Failures() == 0 ? 0 : 1;
}
