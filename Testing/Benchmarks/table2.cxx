// SPDX-License-Identifier: BSD-3-Clause
// The paper's Table 2 (section 5.5, running times): for each surface, the
// time of the initialisation (in the paper: the restricted-CVT boundary
// mesh; here: the surface check, the boundary remeshing, the sampling and
// the first constrained Delaunay triangulation), of global ODT (the local
// L-BFGS phase, the annealing rounds and the final L-BFGS) and of the
// sliver perturbation at 15°, in the paper's setting (uniform density,
// boundary remeshed, no mesh improvement afterwards).
//
//   odt_table2 [--points N] [--threads T] [--seed S] SURFACE.vtp...
//
// Without SURFACE arguments: the cube, the L-shape and the torus of Data/.
// The peak memory printed at the end is the whole run's (run one surface
// per call for each one's own). The peer column is one TetGen CDT of the output's points, measured in the same
// run (best of 3): "total / CDT" says how many CDTs the whole run costs.
// It reports; it asserts nothing (timings are not tests).
#include "odtBenchmarkUtilities.h"
#include "odtPipeline.h"
#include "odtQuality.h"
#include "odtThreads.h"
#include "odtTriangulator.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// Seconds of the stages whose name starts with one of `prefixes`.
double StageSeconds(const odt::MesherResult& r, const std::vector<std::string>& prefixes)
{
  double sum = 0.0;
  for (const odt::StageReport& s : r.stages)
  {
    for (const std::string& p : prefixes)
    {
      if (std::strncmp(s.name, p.c_str(), p.size()) == 0)
      {
        sum += s.seconds;
        break;
      }
    }
  }
  return sum;
}

} // namespace

int main(int argc, char* argv[])
{
  int points = 15000, threads = 0;
  unsigned long long seed = 0;
  std::vector<std::string> surfaces;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if ((a == "--points" || a == "--threads" || a == "--seed") && i + 1 < argc)
    {
      const std::string v = argv[++i];
      if (a == "--points")
      {
        points = std::stoi(v);
      }
      else if (a == "--threads")
      {
        threads = std::stoi(v);
      }
      else
      {
        seed = std::stoull(v);
      }
    }
    else if (!a.empty() && a[0] != '-')
    {
      surfaces.push_back(a);
    }
    else
    {
      std::fprintf(stderr, "usage: odt_table2 [--points N] [--threads T] [--seed S] SURFACE.vtp...\n");
      return 2;
    }
  }
  if (surfaces.empty())
  {
    for (const char* name : { "cube.vtp", "lshape.vtp", "torus.vtp" })
    {
      surfaces.push_back(std::string(ODT_DATA_DIR) + "/" + name);
    }
  }
  std::printf("| surface | vertices | tets | initialisation (s) | global ODT (s) | sliver perturbation 15° (s) | "
              "total (s) | one TetGen CDT (s) | total / CDT | avg radius ratio | min dihedral | max dihedral | "
              "threads |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  int failures = 0;
  for (const std::string& path : surfaces)
  {
    const odt::SurfaceMesh user = odt::bench::ReadSurface(path);
    const odt::Normalisation norm = odt::Normalisation::FromPoints(user.points);
    odt::SurfaceMesh surface = user;
    for (odt::Vec3& p : surface.points)
    {
      p = norm.ToUnit(p);
    }
    odt::MesherParameters p;
    p.numberOfInteriorPoints = points;
    p.optimizer = odt::Optimizer::GlobalODT;
    p.sliverPerturbation = true;
    p.sliverAngleBound = 15.0;
    p.qualityImprovement = false; // the paper's pipeline ends with the sliver perturbation
    p.remeshBoundary = true;
    p.numberOfThreads = threads;
    p.randomSeed = seed;
    const odt::UniformDensity uniform;
    const auto start = Clock::now();
    const odt::PipelineResult r = odt::MeshSurface(surface, uniform, nullptr, p);
    const double total = Seconds(start);
    if (!r.error.empty() || r.mesher.mesh.tets.empty())
    {
      std::printf("| %s | error: %s |\n", path.c_str(), r.error.c_str());
      ++failures;
      continue;
    }
    const double global = StageSeconds(r.mesher, { "local ODT", "global ODT" });
    const double sliver = StageSeconds(r.mesher, { "sliver" });
    // The peer: one TetGen CDT of the same points and boundary, best of 3.
    odt::TetGenTriangulator tetgen(r.boundary.triangles, static_cast<int>(r.boundary.points.size()));
    double cdt = 1e300;
    for (int k = 0; k < 3; ++k)
    {
      const auto t0 = Clock::now();
      tetgen.Triangulate(r.mesher.mesh.points);
      cdt = std::min(cdt, Seconds(t0));
    }
    const odt::QualitySummary q = odt::SummarizeQuality(r.mesher.mesh);
    std::printf("| %s%s | %d | %d | %.2f | %.2f | %.2f | %.2f | %.3f | %.0f | %.3f | %.2f° | %.2f° | %d |\n",
      path.c_str(), r.boundaryRemeshed ? "" : " (boundary kept: remeshing failed)", q.vertices, q.tets,
      total - global - sliver, global, sliver, total, cdt, total / cdt, q.meanRadiusRatio, q.minDihedral,
      q.maxDihedral, odt::ThreadPool::Resolve(threads));
    std::fflush(stdout);
  }
  std::printf("peak memory (max RSS): %.1f MB\n", odt::bench::PeakMemoryMB());
  return failures == 0 ? 0 : 1;
}
