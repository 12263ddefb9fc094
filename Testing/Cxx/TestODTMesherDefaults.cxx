// SPDX-License-Identifier: BSD-3-Clause
// vtkODTMesher in its default mode (issue 12: the boundary remeshed first,
// paper Algorithm 1 step 1) on every surface of Data/: tets only, every one
// of positive volume; the boundary faces form a closed, manifold, outward,
// self-intersection free surface, flagged by BoundaryPoint; every boundary
// vertex lies on the input surface; the volume is close to the enclosed one
// (1e-9 where the input is flat: corners and sharp edges are kept; 3% on
// the curved shapes, whose remeshed triangles are chords of the input's
// facets). One run has no
// setting changed at all.
#include "odtVTKTestUtilities.h"
#include "vtkFieldData.h"
#include "vtkODTMesher.h"

#include <cmath>

using odttest::Check;

namespace
{

/// `full`: every setting at its default (global ODT, sliver perturbation,
/// 1000 interior points); otherwise L-BFGS for 30 iterations at `points`.
void MeshDefault(const std::string& dataDir, const std::string& name, double volumeTolerance, bool full,
  int points = 0)
{
  std::printf("--- %s, %s\n", name.c_str(), full ? "all defaults" : "default boundary mode, L-BFGS 30 iterations");
  vtkSmartPointer<vtkPolyData> surface = odttest::ReadSurface(dataDir + "/" + name);
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  if (!full)
  {
    mesher->SetNumberOfInteriorPoints(points);
    mesher->SetOptimizerToLBFGS();
    mesher->SetMaxIterations(30);
  }
  vtkNew<odttest::MessageCatcher> catcher;
  mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  mesher->AddObserver(vtkCommand::WarningEvent, catcher);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  Check(mesher->GetRemeshBoundary(), "RemeshBoundary is on by default");
  Check(catcher->Errors.empty() && catcher->Warnings.empty() && mesh->GetNumberOfCells() > 0,
    "a mesh, no error, no warning (" + catcher->Errors + catcher->Warnings + ")");
  const odttest::MeshCheck c = odttest::CheckMesh(mesh, surface);
  const odttest::RemeshedBoundaryCheck b = odttest::CheckRemeshedBoundary(mesh, surface);
  const double enclosed = odttest::EnclosedVolume(surface);
  double bounds[6];
  surface->GetBounds(bounds);
  const double diagonal =
    std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) + std::pow(bounds[5] - bounds[4], 2));
  vtkDataArray* remeshed = mesh->GetFieldData()->GetArray("BoundaryRemeshed");
  std::printf("  %lld points, %lld tets; volume %.9f, enclosed %.9f (rel. %.2e); farthest boundary vertex %.2e "
              "(diagonal %.3g)\n",
    static_cast<long long>(mesh->GetNumberOfPoints()), static_cast<long long>(mesh->GetNumberOfCells()), c.volume,
    enclosed, std::abs(c.volume - enclosed) / enclosed, b.maxDistance, diagonal);
  Check(c.nonTetra == 0 && c.nonPositive == 0, "tetrahedra only, every one of positive volume");
  Check(b.closedManifold, "the boundary faces are closed, manifold, outward and free of self-intersections (" +
      b.problem + ")");
  Check(b.flagsMatch, "BoundaryPoint is 1 exactly on the boundary faces' vertices");
  Check(b.maxDistance <= 1e-9 * diagonal, "every boundary vertex is on the input surface (1e-9 of the diagonal)");
  char what[160];
  std::snprintf(what, sizeof(what), "the volume is the enclosed volume within %.0e relative", volumeTolerance);
  Check(std::abs(c.volume - enclosed) <= volumeTolerance * enclosed, what);
  Check(remeshed && remeshed->GetTuple1(0) == 1.0, "field data BoundaryRemeshed = 1");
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
  MeshDefault(data, "cube_coarse.vtp", 1e-9, true);
  MeshDefault(data, "cube.vtp", 1e-9, false, 800);
  MeshDefault(data, "lshape.vtp", 1e-9, false, 800);
  MeshDefault(data, "thin_thick.vtp", 1e-9, false, 800);
  // Curved shapes: the remeshed triangles are chords across the input's
  // facets, coarser than them here (measured 1.0-1.9% less volume).
  MeshDefault(data, "sphere.vtp", 3e-2, false, 600);
  MeshDefault(data, "torus.vtp", 3e-2, false, 600);
  MeshDefault(data, "cad_cylinder.vtp", 3e-2, false, 600);
  return odttest::Failures() == 0 ? 0 : 1;
}
