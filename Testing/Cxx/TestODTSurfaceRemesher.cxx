// SPDX-License-Identifier: BSD-3-Clause
// vtkODTSurfaceRemesher and vtkODTMesher::RemeshBoundary on the shapes of
// Data/: sharp features kept exactly, a closed manifold output of the same
// volume, triangle size following a density grid, bad input refused with a
// message, and a raw CAD surface giving far fewer slivers once remeshed.
#include "odtVTKTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkImageData.h"
#include "vtkODTMesher.h"
#include "vtkODTSizingField.h"
#include "vtkODTSurfaceRemesher.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>

using odttest::Check;

namespace
{

/// Reduced (the sanitizer tier): half the surface and interior points (and
/// a coarser sizing grid, fewer iterations); the same checks.
int Points(int n)
{
  return odttest::Reduced() ? n / 2 : n;
}

struct Run
{
  vtkSmartPointer<vtkPolyData> output;
  std::string errors, warnings;
};

Run Remesh(vtkPolyData* surface, int points, vtkImageData* density = nullptr, int surfaceRepair = 1)
{
  vtkNew<vtkODTSurfaceRemesher> remesher;
  remesher->SetSurfaceRepair(surfaceRepair);
  remesher->SetInputData(surface);
  if (density)
  {
    remesher->SetInputData(1, density);
  }
  remesher->SetNumberOfSurfacePoints(points);
  vtkNew<odttest::MessageCatcher> catcher;
  remesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  remesher->AddObserver(vtkCommand::WarningEvent, catcher);
  remesher->Update();
  Run r;
  r.output = remesher->GetOutput();
  r.errors = catcher->Errors;
  r.warnings = catcher->Warnings;
  return r;
}

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

/// Boundary plus non-manifold edges: 0 for a closed manifold surface.
vtkIdType OpenOrNonManifoldEdges(vtkPolyData* surface)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(surface);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfCells();
}

void TestCube(const std::string& data)
{
  auto cube = odttest::ReadSurface(data + "/cube_coarse.vtp");
  const int request = Points(1200);
  const Run r = Remesh(cube, request);
  vtkPolyData* out = r.output;
  std::printf("cube: %lld vertices, %lld triangles, min angle %.2f (input %.2f), mean min angle %.2f\n",
    static_cast<long long>(out->GetNumberOfPoints()), static_cast<long long>(out->GetNumberOfPolys()),
    Field(out, "MinTriangleAngle"), Field(out, "InputMinTriangleAngle"), Field(out, "MeanMinTriangleAngle"));
  Check(r.errors.empty() && out->GetNumberOfPolys() > 0, "cube: remeshed without error");
  // The 8 corners of [-1, 1]^3 are output vertices, bit for bit.
  int corners = 0;
  double worst = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    corners += std::abs(p[0]) == 1.0 && std::abs(p[1]) == 1.0 && std::abs(p[2]) == 1.0;
    const double q = std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
    worst = std::max(worst, std::abs(q - 1.0));
  }
  std::printf("  largest distance of a vertex to the cube: %.3g\n", worst);
  Check(corners == 8, "cube: the 8 corners are output vertices, exactly");
  Check(worst <= 1e-12, "cube: every output vertex within 1e-12 of the cube");
  Check(Field(out, "Corners") == 8 && Field(out, "FeatureCurves") == 12, "cube: 8 corners, 12 feature curves");
  Check(Field(out, "FilledNoiseSpots") == 0, "cube: no spot taken for scan noise (FilledNoiseSpots 0)");
  Check(OpenOrNonManifoldEdges(out) == 0, "cube: output closed and manifold");
  const double volume = odttest::EnclosedVolume(out);
  std::printf("  enclosed volume %.12f\n", volume);
  Check(std::abs(volume - 8.0) < 1e-9, "cube: enclosed volume 8 within 1e-9");
  Check(std::abs(out->GetNumberOfPoints() - request) < request / 10, "cube: vertex count within 10% of the request");
  Check(out->GetPointData()->GetArray("FeatureType") && out->GetCellData()->GetArray("MinAngle"),
    "cube: FeatureType and MinAngle arrays");
}

void TestDensity(const std::string& data)
{
  // ρ = exp(2x) on a grid: ρ_s = ρ^(4/5), edges ∝ ρ_s^(-1/4) = ρ^(-1/5).
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(23, 23, 23);
  grid->SetOrigin(-1.1, -1.1, -1.1);
  grid->SetSpacing(0.1, 0.1, 0.1);
  vtkNew<vtkDoubleArray> rho;
  rho->SetName("Density");
  rho->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    rho->SetValue(i, std::exp(2.0 * p[0]));
  }
  grid->GetPointData()->SetScalars(rho);
  auto cube = odttest::ReadSurface(data + "/cube.vtp");
  const Run r = Remesh(cube, Points(3000), grid);
  vtkPolyData* out = r.output;
  Check(r.errors.empty() && out->GetNumberOfPolys() > 0, "graded cube: remeshed without error");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  vtkCellArray* polys = out->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (int i = 0; i < 3; ++i)
    {
      double a[3], b[3];
      out->GetPoint(ids[i], a);
      out->GetPoint(ids[(i + 1) % 3], b);
      const double x = 0.8 * 2.0 * 0.5 * (a[0] + b[0]); // log ρ_s at the midpoint
      const double y = 0.5 * std::log(vtkMath::Distance2BetweenPoints(a, b));
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++n;
    }
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("graded cube: %lld vertices, slope of log edge length against log surface density %.4f "
              "(ideal -0.25), min angle %.2f\n",
    static_cast<long long>(out->GetNumberOfPoints()), slope, Field(out, "MinTriangleAngle"));
  Check(std::abs(slope + 0.25) < 0.04, "graded cube: edge length follows rho_s^(-1/4) (slope within 0.04)");
  Check(OpenOrNonManifoldEdges(out) == 0, "graded cube: output closed and manifold");
}

void TestBadInput(const std::string& data)
{
  vtkNew<vtkPolyData> empty;
  Run r = Remesh(empty, 500);
  Check(r.errors.find("Empty input") != std::string::npos && r.output->GetNumberOfPoints() == 0,
    "empty input: error, empty output");

  auto cube = odttest::ReadSurface(data + "/cube_coarse.vtp");
  auto open = odttest::WithoutFirstTriangle(cube);
  // SurfaceRepair Off: refused (the default, Auto, fills the hole: TestODTSurfaceRepair).
  r = Remesh(open, 500, nullptr, 0);
  Check(r.errors.find("open surface") != std::string::npos && r.output->GetNumberOfPoints() == 0,
    "open surface: error mentioning 'open surface', empty output");
  if (r.errors.find("open surface") == std::string::npos)
  {
    std::printf("      got: %s\n", r.errors.c_str());
  }

  vtkNew<vtkPolyData> nan;
  nan->DeepCopy(cube);
  nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  r = Remesh(nan, 500);
  Check(r.errors.find("non-finite") != std::string::npos && r.output->GetNumberOfPoints() == 0,
    "NaN coordinates: error, empty output");

  vtkNew<vtkImageData> negative;
  negative->SetDimensions(3, 3, 3);
  negative->SetOrigin(-1, -1, -1);
  negative->SetSpacing(1, 1, 1);
  vtkNew<vtkDoubleArray> values;
  values->SetName("Density");
  values->SetNumberOfTuples(27);
  values->Fill(-1.0);
  negative->GetPointData()->SetScalars(values);
  r = Remesh(cube, 500, negative);
  Check(r.errors.find("negative") != std::string::npos && r.output->GetNumberOfPoints() == 0,
    "negative density: error, empty output");
}

/// The sizing field's SurfaceDensity drives the remesher: the thin fin of
/// Data/thin_thick.vtp gets a finer boundary than the block.
void TestSizingFieldSurfaceDensity(const std::string& data)
{
  auto thinThick = odttest::ReadSurface(data + "/thin_thick.vtp");
  vtkNew<vtkODTSizingField> sizing;
  sizing->SetInputData(thinThick);
  if (odttest::Reduced())
  {
    sizing->SetDimensions(32, 19, 19);
  }
  else
  {
    sizing->SetDimensions(48, 28, 28);
  }
  vtkNew<vtkODTSurfaceRemesher> remesher;
  remesher->SetInputData(thinThick);
  remesher->SetInputConnection(1, sizing->GetOutputPort());
  remesher->SetNumberOfSurfacePoints(Points(3000));
  vtkNew<odttest::MessageCatcher> catcher;
  remesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  remesher->Update();
  vtkPolyData* out = remesher->GetOutput();
  Check(catcher->Errors.empty() && out->GetNumberOfPolys() > 0, "thin_thick with the sizing field: remeshed");
  // Mean edge length on the fin (x > 1.05) and on the block's faces away
  // from the fin and from the block's edges (x < 0.5, |y|, |z| < 0.7).
  double sum[2] = { 0, 0 };
  int count[2] = { 0, 0 };
  vtkIdType npts;
  const vtkIdType* ids;
  for (out->GetPolys()->InitTraversal(); out->GetPolys()->GetNextCell(npts, ids);)
  {
    double a[3], b[3];
    for (int i = 0; i < 3; ++i)
    {
      out->GetPoint(ids[i], a);
      out->GetPoint(ids[(i + 1) % 3], b);
      const double m[3] = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
      const int where = m[0] > 1.05 ? 0 : (m[0] < 0.5 && std::abs(m[1]) < 0.7 && std::abs(m[2]) < 0.7 ? 1 : -1);
      if (where >= 0)
      {
        sum[where] += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
        ++count[where];
      }
    }
  }
  const double fin = sum[0] / std::max(1, count[0]), block = sum[1] / std::max(1, count[1]);
  std::printf("thin_thick: %lld vertices; mean boundary edge %.4f on the fin, %.4f on the block (ratio %.2f)\n",
    static_cast<long long>(out->GetNumberOfPoints()), fin, block, block / fin);
  Check(count[0] > 0 && count[1] > 0 && block > 2.0 * fin,
    "thin_thick: boundary edges on the block are over twice as long as on the fin");
}

/// Slivers of the tet mesh of a raw CAD surface, without and with boundary remeshing.
void TestMesherRemeshBoundary(const std::string& data)
{
  auto cylinder = odttest::ReadSurface(data + "/cad_cylinder.vtp");
  double slivers[2] = { 0, 0 };
  for (int remesh = 0; remesh < 2; ++remesh)
  {
    vtkNew<vtkODTMesher> mesher;
    mesher->SetInputData(cylinder);
    mesher->SetNumberOfInteriorPoints(Points(1500));
    mesher->SetOptimizerToLBFGS();
    mesher->SetMaxIterations(odttest::Reduced() ? 20 : 60);
    mesher->SetSliverPerturbation(false); // compare what the boundary allows the optimiser
    mesher->SetRemeshBoundary(remesh == 1);
    vtkNew<odttest::MessageCatcher> catcher;
    mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
    mesher->Update();
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    Check(catcher->Errors.empty() && mesh->GetNumberOfCells() > 0,
      std::string("cad cylinder: meshed ") + (remesh ? "with" : "without") + " boundary remeshing");
    double range[2] = { 0, 0 };
    mesh->GetCellData()->GetArray("Volume")->GetRange(range);
    Check(range[0] > 0.0, std::string("cad cylinder: every tet has positive volume (") +
        (remesh ? "remeshed" : "raw") + ")");
    slivers[remesh] = Field(mesh, "SliversBelow10");
    const double boundaryAngle = Field(mesh, "BoundaryMinTriangleAngle");
    Check(Field(mesh, "BoundaryRemeshed") == remesh && (remesh ? boundaryAngle >= 30.0 : boundaryAngle < 5.0),
      std::string("cad cylinder: field data BoundaryRemeshed and BoundaryMinTriangleAngle (") +
        std::to_string(boundaryAngle) + ")");
    std::printf("  %s boundary: %lld vertices, %lld tets, min dihedral %.2f, %g tets below 10 degrees, "
                "%g below 20\n",
      remesh ? "remeshed" : "raw", static_cast<long long>(mesh->GetNumberOfPoints()),
      static_cast<long long>(mesh->GetNumberOfCells()), Field(mesh, "MinDihedralAngle"), slivers[remesh],
      Field(mesh, "SliversBelow20"));
  }
  Check(slivers[1] * 10 < slivers[0], "cad cylinder: remeshing the boundary removes >90% of the slivers (< 10 deg)");
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Data";
  if (odttest::Reduced())
  {
    std::printf("reduced (ODT_TEST_REDUCED): half the surface and interior points, sizing grid 32 x 19 x 19 (of 48 x "
                "28 x 28), 20 of 60 iterations\n");
  }
  TestBadInput(data);
  TestCube(data);
  TestDensity(data);
  TestSizingFieldSurfaceDensity(data);
  TestMesherRemeshBoundary(data);
  return odttest::Failures() == 0 ? 0 : 1;
}
