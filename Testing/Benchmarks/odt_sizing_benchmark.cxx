// SPDX-License-Identifier: BSD-3-Clause
// odt_sizing_benchmark: the cost of the automatic sizing field
// (odtSizingField.h) on one surface, stage by stage.
//
//   odt_sizing_benchmark SURFACE.vtp [--dimensions N] [--loop L] [--target-triangles T] [--save OUT.vtp]
//
// The grid is N points per axis over the bounding box plus 5% of its largest
// extent on each side (vtkODTSizingField's default layout); the surface
// sample spacing is the smallest grid spacing (the default). --loop applies
// L levels of Loop subdivision and --target-triangles a quadric decimation
// first, to make surfaces of a given size from the ones at hand (--save
// writes that surface, inline binary, e.g. to time the VTK filter on it). Prints the
// time of each stage (sampling, TetGen Delaunay, poles, lfs search,
// propagation), the peak resident memory (getrusage), and as the peer cost
// one plain TetGen Delaunay tetrahedralisation of the same samples (the
// ratio of our total to it). Timings are never asserted in tests.
#include "odtBenchmarkUtilities.h"
#include "odtSizingField.h"
#include "odtSurfaceCheck.h"

#include "vtkLoopSubdivisionFilter.h"
#include "vtkQuadricDecimation.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataWriter.h"


#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))
  {
    std::printf("usage: %s SURFACE.vtp [--dimensions N (128)] [--loop L (0)] [--target-triangles T (0: none)] "
                "[--save OUT.vtp]\n",
      argv[0]);
    return argc < 2 ? 2 : 0;
  }
  const std::string path = argv[1];
  int dimensions = 128, loop = 0;
  long target = 0;
  std::string save;
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string arg = argv[i];
    if (arg == "--dimensions")
      dimensions = std::atoi(argv[i + 1]);
    else if (arg == "--loop")
      loop = std::atoi(argv[i + 1]);
    else if (arg == "--target-triangles")
      target = std::atol(argv[i + 1]);
    else if (arg == "--save")
      save = argv[i + 1];
    else
    {
      std::fprintf(stderr, "unknown option %s\n", arg.c_str());
      return 2;
    }
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(reader->GetOutputPort());
  vtkSmartPointer<vtkAlgorithm> last = triangles;
  vtkNew<vtkLoopSubdivisionFilter> subdivide;
  if (loop > 0)
  {
    subdivide->SetInputConnection(last->GetOutputPort());
    subdivide->SetNumberOfSubdivisions(loop);
    last = subdivide;
  }
  vtkNew<vtkQuadricDecimation> decimate;
  if (target > 0)
  {
    last->Update();
    const double n = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0))->GetNumberOfPolys();
    decimate->SetInputConnection(last->GetOutputPort());
    decimate->SetTargetReduction(std::max(0.0, 1.0 - target / n));
    decimate->VolumePreservationOn();
    last = decimate;
  }
  last->Update();
  if (!save.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputConnection(last->GetOutputPort());
    writer->SetFileName(save.c_str());
    writer->SetDataModeToBinary(); // inline: appended mode breaks ParaView 5.11's readers on Debian 12
    writer->Write();
  }
  odt::SurfaceMesh surface = odt::bench::FromPolyData(vtkPolyData::SafeDownCast(last->GetOutputDataObject(0)));
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(surface);
  if (!report.ok)
  {
    std::fprintf(stderr, "invalid surface: %s\n", report.message.c_str());
    return 1;
  }
  odt::Vec3 lo = surface.points.front(), hi = lo;
  for (const auto& p : surface.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin = 0.05 * (hi - lo).maxCoeff();
  odt::UniformGrid grid;
  grid.dimensions = { dimensions, dimensions, dimensions };
  grid.origin = lo - odt::Vec3::Constant(margin);
  for (int a = 0; a < 3; ++a)
    grid.spacing[a] = (hi[a] - lo[a] + 2 * margin) / (dimensions - 1);

  const odt::SizingFieldParameters parameters;
  const auto start = std::chrono::steady_clock::now();
  const odt::SizingFieldResult r = odt::ComputeSizingField(surface, grid, parameters);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.error.empty())
  {
    std::fprintf(stderr, "sizing field failed: %s\n", r.error.c_str());
    return 1;
  }
  const double peak = odt::bench::PeakMemoryMB();
  const auto peerStart = std::chrono::steady_clock::now();
  const long peerTets = odt::DelaunayTetrahedraCount(r.samples.points);
  const double peer = std::chrono::duration<double>(std::chrono::steady_clock::now() - peerStart).count();

  double lfsMin = 1e300, lfsMax = 0, muMin = 1e300, muMax = 0;
  for (double l : r.samples.lfs)
  {
    lfsMin = std::min(lfsMin, l);
    lfsMax = std::max(lfsMax, l);
  }
  for (double m : r.sizing)
  {
    muMin = std::min(muMin, m);
    muMax = std::max(muMax, m);
  }
  const odt::SizingTimings& t = r.timings;
  std::printf("| surface | triangles | grid | samples | Delaunay tets | poles | sampling s | Delaunay s | poles s | "
              "lfs search s | propagation s | total s | peak RSS MB | TetGen Delaunay s (peer) | total / peer |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::printf("| %s%s | %zu | %d^3 | %zu | %d | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f | %.3f | %.2f |\n",
    path.substr(path.find_last_of('/') + 1).c_str(),
    loop ? (" (Loop x" + std::to_string(loop) + (target ? ", decimated" : "") + ")").c_str() : (target ? " (decimated)" : ""),
    surface.triangles.size(), dimensions, r.samples.points.size(), r.samples.tetrahedra, r.samples.poles.size(),
    t.sampling, t.delaunay, t.poles, t.lfsSearch, t.propagation, wall, peak, peer, peer > 0 ? wall / peer : 0.0);
  std::printf("\nlfs on the surface %.4g .. %.4g; sizing %.4g .. %.4g (clamps %.4g .. %.4g); peer Delaunay %ld tets\n",
    lfsMin, lfsMax, muMin, muMax, r.minimumSize, r.maximumSize, peerTets);
  return 0;
}
