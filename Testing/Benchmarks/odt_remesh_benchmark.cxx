// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the boundary remesher (odtSurfaceRemesher.h), run by hand:
//
//   odt_remesh_benchmark SURFACE.vtp [--points N] [--feature-angle DEG]
//                        [--tets N] [--histogram FILE.csv] [--write OUT.vtp]
//
// Prints the remeshing time and peak memory, the triangle-angle statistics
// (minimum, mean smallest angle, share below 30°) before and after, and, as
// the peer measured in the same run, the time of one TetGen constrained
// Delaunay tetrahedralisation of the remeshed surface (what every mesher
// evaluation then costs). With --tets N it also meshes the raw and the
// remeshed surface with N interior points (L-BFGS, sliver perturbation at
// 15°) and compares their slivers. --histogram writes the smallest-angle
// histogram (5° bins) of both surfaces; --write the remeshed surface, with
// its vertex kinds (point array Kind: 0 face, 1 feature, 2 corner).
#include "odtBenchmarkUtilities.h"
#include "odtMesher.h"
#include "odtQuality.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceRemesher.h"
#include "odtTriangulator.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"


#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{

double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<int> Histogram(const odt::SurfaceMesh& s)
{
  std::vector<int> bins(12, 0); // smallest angle in [0, 60]
  for (double a : odt::TriangleMinAngles(s))
  {
    ++bins[std::min(11, static_cast<int>(a / 5.0))];
  }
  return bins;
}

void PrintAngles(const char* what, const odt::SurfaceMesh& s)
{
  const odt::TriangleAngleSummary a = odt::SummarizeTriangleAngles(s);
  std::printf("%-9s %7zu vertices %7d triangles  min angle %6.2f  mean min angle %6.2f  max angle %6.2f  "
              "%5.1f%% below 30\n",
    what, s.points.size(), a.triangles, a.minAngle, a.meanMinAngle, a.maxAngle, 100.0 * a.below30 / a.triangles);
}

void MeshAndReport(const char* what, const odt::SurfaceMesh& boundary, int points)
{
  odt::UniformDensity uniform;
  odt::MesherParameters p;
  p.optimizer = odt::Optimizer::LBFGS;
  p.numberOfInteriorPoints = points;
  p.sliverPerturbation = true;
  p.randomSeed = 1;
  odt::MesherResult r;
  const auto start = std::chrono::steady_clock::now();
  odt::GenerateMesh(boundary, uniform, p, r);
  const double t = Seconds(start);
  if (!r.error.empty())
  {
    std::printf("tets from %s: error: %s\n", what, r.error.c_str());
    return;
  }
  const odt::QualitySummary q = odt::SummarizeQuality(r.mesh);
  std::printf("tets from %-9s %7d vertices %8d tets  %6.1f s  mean radius ratio %.4f  dihedral %.2f..%.2f  "
              "%d below 10, %d below 20; below 15: %d with a free vertex, %d locked (4 boundary vertices)\n",
    what, q.vertices, q.tets, t, q.meanRadiusRatio, q.minDihedral, q.maxDihedral, q.slivers10, q.slivers20,
    r.slivers, r.lockedSlivers);
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: odt_remesh_benchmark SURFACE.vtp [--points N] [--feature-angle DEG] [--tets N] "
                         "[--histogram FILE.csv] [--write OUT.vtp]\n");
    return 2;
  }
  const std::string path = argv[1];
  int points = 10000, tets = 0;
  double featureAngle = 60.0;
  std::string histogramPath, writePath;
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string arg = argv[i];
    if (arg == "--points")
      points = std::atoi(argv[i + 1]);
    else if (arg == "--feature-angle")
      featureAngle = std::atof(argv[i + 1]);
    else if (arg == "--tets")
      tets = std::atoi(argv[i + 1]);
    else if (arg == "--histogram")
      histogramPath = argv[i + 1];
    else if (arg == "--write")
      writePath = argv[i + 1];
    else
    {
      std::fprintf(stderr, "unknown option %s\n", arg.c_str());
      return 2;
    }
  }
  odt::SurfaceMesh input = odt::bench::ReadSurface(path);
  const odt::Normalisation frame = odt::Normalisation::FromPoints(input.points);
  for (odt::Vec3& p : input.points)
  {
    p = frame.ToUnit(p);
  }
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(input);
  if (!report.ok)
  {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), report.message.c_str());
    return 1;
  }
  std::printf("surface %s, %zu triangles, %d requested vertices, feature angle %g\n", path.c_str(),
    input.triangles.size(), points, featureAngle);

  odt::SurfaceRemeshParameters parameters;
  parameters.numberOfPoints = points;
  parameters.featureAngle = featureAngle;
  odt::UniformDensity uniform;
  const auto start = std::chrono::steady_clock::now();
  const odt::SurfaceRemeshResult r = odt::RemeshSurface(input, uniform, parameters);
  const double remeshSeconds = Seconds(start);
  if (!r.error.empty())
  {
    std::fprintf(stderr, "remeshing failed: %s\n", r.error.c_str());
    return 1;
  }
  PrintAngles("input", input);
  PrintAngles("remeshed", r.surface);
  std::printf("features  %d edges, %d curves, %d corners; %d local refinement(s) against self-intersections; "
              "repair: %d collapses, %d tidy-up operations; %d crowded spot(s) of noise filled\n",
    r.featureEdges, r.featureCurves, r.corners, r.refinements, r.repairCollapses, r.tidyOperations,
    r.filledNoiseSpots);

  odt::TetGenTriangulator tetgen(r.surface.triangles, static_cast<int>(r.surface.points.size()));
  const auto peerStart = std::chrono::steady_clock::now();
  const odt::TriangulationResult cdt = tetgen.Triangulate(r.surface.points);
  const double peerSeconds = Seconds(peerStart);
  std::printf("time      remesh %.3f s (includes the output check), peak memory %.1f MB; one TetGen CDT of the "
              "remeshed surface %.3f s (%s); ratio %.1f\n",
    remeshSeconds, odt::bench::PeakMemoryMB(), peerSeconds, cdt.status == odt::TriangulationStatus::Ok ? "ok" : "failed",
    remeshSeconds / peerSeconds);

  if (!histogramPath.empty())
  {
    std::ofstream csv(histogramPath);
    csv << "BinStart,BinEnd,Input,Remeshed\n";
    const std::vector<int> a = Histogram(input), b = Histogram(r.surface);
    for (int i = 0; i < 12; ++i)
    {
      csv << 5 * i << "," << 5 * (i + 1) << "," << a[i] << "," << b[i] << "\n";
    }
  }
  if (!writePath.empty())
  {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    for (const odt::Vec3& p : r.surface.points)
    {
      const odt::Vec3 q = frame.FromUnit(p);
      pts->InsertNextPoint(q.data());
    }
    vtkNew<vtkCellArray> polys;
    for (const odt::Triangle& t : r.surface.triangles)
    {
      const vtkIdType ids[3] = { t[0], t[1], t[2] };
      polys->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    vtkNew<vtkDoubleArray> kind; // 0 face, 1 feature, 2 corner (SurfaceVertexKind)
    kind->SetName("Kind");
    for (odt::SurfaceVertexKind k : r.kinds)
    {
      kind->InsertNextValue(static_cast<double>(k));
    }
    pd->GetPointData()->AddArray(kind);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(pd);
    writer->SetFileName(writePath.c_str());
    writer->SetDataModeToBinary();
    writer->Write();
  }
  if (tets > 0)
  {
    MeshAndReport("input", input, tets);
    MeshAndReport("remeshed", r.surface, tets);
  }
  return 0;
}
