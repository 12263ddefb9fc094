// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the ODT optimisers on a surface of Data/ (default: the cube
// (-1,1)^3 with 9009 vertices in total, the paper's Table 1 setting).
//
//   odt_benchmark [--surface FILE.vtp] [--density GRID.vti] [--total-vertices N | --points N]
//                 [--optimizers lbfgs,global,avv] [--seeds K] [--seed S] [--max-iterations K]
//                 [--tolerance T] [--rounds M] [--sliver-rounds R] [--history-dir DIR]
//                 [--triangulator incremental,tetgen] [--threads N] [--grid-cube N]
//
// --grid-cube N replaces the surface by the cube (-1,1)^3 with N x N squares
// per face (for scale runs, a boundary as fine as the interior).
//
// For each optimiser and seed it reports iterations, energy, wall time, the
// time spent in TetGen, the quality summary, and the peer ratio the project
// tracks: the time of one optimiser iteration divided by the time of one
// TetGen constrained Delaunay tetrahedralisation of the same points, measured
// in the same run. Peak memory (max RSS) of the process is printed at the end.
// It reports; it asserts nothing (timings are not tests).
#include "odtBenchmarkUtilities.h"
#include "odtIncrementalTriangulator.h"
#include "odtMesher.h"
#include "odtQuality.h"
#include "odtSurfaceCheck.h"
#include "odtTestShapes.h" // GridCube, for --grid-cube
#include "odtThreads.h"
#include "odtTriangulator.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkImageBSplineCoefficients.h"
#include "vtkImageBSplineInterpolator.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"


#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using Clock = std::chrono::steady_clock;
using odt::bench::MakeGridDensity; // shared with odt_table1 (odtBenchmarkUtilities.h)
using odt::bench::ReadSurface;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// CPU time of the process (all threads), user + system.
double CpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}


} // namespace

int main(int argc, char* argv[])
{
  std::string surfacePath = std::string(ODT_DATA_DIR) + "/cube.vtp", densityPath, historyDir;
  int totalVertices = 9009, points = -1, seeds = 1, maxIterations = 200, rounds = 20, sliverRounds = 60;
  std::uint64_t seed = 0;
  double tolerance = 1e-3;
  std::string optimizers = "lbfgs,global,avv";
  std::string triangulators = "incremental";
  int threads = 0, gridCube = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "odt_benchmark: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--surface")
      surfacePath = value();
    else if (a == "--density")
      densityPath = value();
    else if (a == "--total-vertices")
      totalVertices = std::stoi(value());
    else if (a == "--points")
      points = std::stoi(value());
    else if (a == "--optimizers")
      optimizers = value();
    else if (a == "--seeds")
      seeds = std::stoi(value());
    else if (a == "--seed")
      seed = std::stoull(value());
    else if (a == "--max-iterations")
      maxIterations = std::stoi(value());
    else if (a == "--tolerance")
      tolerance = std::stod(value());
    else if (a == "--rounds")
      rounds = std::stoi(value());
    else if (a == "--sliver-rounds")
      sliverRounds = std::stoi(value());
    else if (a == "--triangulator")
      triangulators = value();
    else if (a == "--threads")
      threads = std::stoi(value());
    else if (a == "--grid-cube")
      gridCube = std::stoi(value());
    else if (a == "--history-dir")
      historyDir = value();
    else
    {
      std::fprintf(stderr, "odt_benchmark: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  odt::SurfaceMesh user = gridCube > 0 ? odt::test::GridCube(gridCube, -1.0, 1.0) : ReadSurface(surfacePath);
  if (gridCube > 0)
  {
    surfacePath = "cube (-1,1)^3, " + std::to_string(gridCube) + "x" + std::to_string(gridCube) + " squares per face";
  }
  const odt::Normalisation norm = odt::Normalisation::FromPoints(user.points);
  odt::SurfaceMesh boundary = user;
  for (odt::Vec3& p : boundary.points)
  {
    p = norm.ToUnit(p);
  }
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(boundary);
  if (!report.ok)
  {
    std::fprintf(stderr, "odt_benchmark: %s\n", report.message.c_str());
    return 1;
  }
  if (points < 0)
  {
    points = std::max(0, totalVertices - static_cast<int>(boundary.points.size()));
  }
  odt::UniformDensity uniform;
  std::unique_ptr<odt::DensityField> grid;
  vtkNew<vtkXMLImageDataReader> densityReader;
  if (!densityPath.empty())
  {
    densityReader->SetFileName(densityPath.c_str());
    densityReader->Update();
    grid = MakeGridDensity(densityReader->GetOutput(), norm);
  }
  const odt::DensityField& density = grid ? static_cast<const odt::DensityField&>(*grid) : uniform;
  const double energyUnit = std::pow(norm.scale, 5);

  std::printf("surface %s: %zu vertices, %zu triangles; %d interior points%s%s\n", surfacePath.c_str(),
    boundary.points.size(), boundary.triangles.size(), points, densityPath.empty() ? "" : "; density ",
    densityPath.c_str());
  std::printf("| optimizer | seed | vertices | tets | iterations | evaluations | stop | energy | time (s) | "
              "TetGen share | one CDT (s) | iteration / CDT | avg RR | min RR | min dihedral | max dihedral | "
              "<10° | <20° |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::stringstream list(optimizers);
  std::string name;
  while (std::getline(list, name, ','))
  {
    odt::MesherParameters p;
    p.numberOfInteriorPoints = points;
    p.sliverPerturbation = false; // these measure the optimiser alone
    p.qualityImprovement = name.find("+improve") != std::string::npos;
    p.maxIterations = maxIterations;
    p.gradientTolerance = tolerance;
    p.globalRounds = rounds;
    p.numberOfThreads = threads;
    // "global+sliver20": an optimiser, then sliver perturbation at 20°;
    // "+improve" adds the quality improvement (odtImproveMesh.h).
    const std::string base = name.substr(0, name.find('+'));
    p.optimizer = base == "avv" ? odt::Optimizer::AVV
      : base == "lbfgs"         ? odt::Optimizer::LBFGS
                                : odt::Optimizer::GlobalODT;
    if (const size_t plus = name.find("+sliver"); plus != std::string::npos)
    {
      p.sliverPerturbation = true;
      p.sliverAngleBound = std::stod(name.substr(plus + 7, name.find('+', plus + 1) - plus - 7));
      p.sliverRounds = sliverRounds;
    }
    std::stringstream kinds(triangulators);
    std::string kind;
    while (std::getline(kinds, kind, ','))
    for (int s = 0; s < seeds; ++s)
    {
      p.randomSeed = seed + s;
      odt::MesherResult r;
      const int nb = static_cast<int>(boundary.points.size());
      std::unique_ptr<odt::Triangulator> triangulator;
      odt::IncrementalTriangulator* incremental = nullptr;
      if (kind == "tetgen")
      {
        triangulator = std::make_unique<odt::TetGenTriangulator>(boundary.triangles, nb);
      }
      else
      {
        auto own = std::make_unique<odt::IncrementalTriangulator>(boundary.triangles, nb);
        incremental = own.get();
        triangulator = std::move(own);
      }
      const auto start = Clock::now();
      const double cpuStart = CpuSeconds();
      odt::GenerateMesh(boundary, density, p, r, nullptr, triangulator.get());
      const double total = Seconds(start);
      const double cpu = CpuSeconds() - cpuStart;
      const double meshingPeakMB = odt::bench::PeakMemoryMB(); // before the peer CDT below
      const std::string label = name + " (" + kind + ")";
      if (!r.error.empty())
      {
        std::printf("| %s | %llu | error: %s |\n", label.c_str(), static_cast<unsigned long long>(p.randomSeed),
          r.error.c_str());
        continue;
      }
      // The peer: one TetGen CDT of the same final points, 3 times, best.
      odt::TetGenTriangulator tetgen(boundary.triangles, static_cast<int>(boundary.points.size()));
      double cdt = 1e300;
      for (int k = 0; k < 3; ++k)
      {
        const auto t0 = Clock::now();
        tetgen.Triangulate(r.mesh.points);
        cdt = std::min(cdt, Seconds(t0));
      }
      const odt::QualitySummary q = odt::SummarizeQuality(r.mesh);
      const double perIteration = total / std::max(1, r.iterations);
      std::printf("| %s | %llu | %d | %d | %d | %d | %s | %.6e | %.2f | %.0f%% | %.4f | %.2f | %.4f | %.4f | %.2f | "
                  "%.2f | %d | %d |\n",
        label.c_str(), static_cast<unsigned long long>(p.randomSeed), q.vertices, q.tets, r.iterations,
        r.evaluations, odt::ToString(r.stopReason), r.energy * energyUnit, total,
        100.0 * r.triangulationSeconds / total, cdt, perIteration / cdt, q.meanRadiusRatio, q.minRadiusRatio,
        q.minDihedral, q.maxDihedral, q.slivers10, q.slivers20);
      if (incremental)
      {
        const odt::RelocationStatistics& st = incremental->GetStatistics();
        const double iterations = std::max(1, r.iterations);
        std::printf("|  | relocation: %.2f evaluations/iteration, %.1f flips/iteration (2-3 %ld, 3-2 %ld, 4-4 %ld), "
                    "%.1f%% of %ld moves certified, %ld inverted (%ld stepwise), %ld region re-triangulations "
                    "(%ld failed), %ld stuck faces (%ld kept), rebuilds %ld (first %ld, point set %ld, many "
                    "inversions %ld, failed repair %ld; %ld by insertion, %ld by TetGen), %.2f s inside TetGen, "
                    "%.0f bytes/tet in the mesh; peak memory of the meshing %.1f MB (%.0f bytes/tet); CPU time "
                    "%.2f s (%.4f s per iteration) on %d threads |\n",
          r.evaluations / iterations, (st.flips23 + st.flips32 + st.flips44) / iterations, st.flips23, st.flips32,
          st.flips44, 100.0 * st.certifiedMoves / std::max(1L, st.movedVertices), st.movedVertices,
          st.invertedVertices, st.stepwiseMoves, st.regionRepairs, st.regionFailures, st.stuckFaces,
          st.keptNonDelaunayFaces, st.rebuilds, st.rebuildsInitial, st.rebuildsPointSet, st.rebuildsManyInversions,
          st.rebuildsFailedRepair, st.insertionBuilds, st.tetgenBuilds, st.tetgenSeconds,
          static_cast<double>(incremental->MemoryBytes()) / std::max(1, incremental->GetMesh().GetNumberOfTets()),
          meshingPeakMB, meshingPeakMB * 1048576.0 / std::max(1, q.tets), cpu, cpu / iterations,
          odt::ThreadPool::Resolve(threads));
      }
      if (p.sliverPerturbation)
      {
        std::printf("|  | sliver perturbation at %g°: %d rounds, %d moves kept, %.2f s (%.0f%% of the optimiser's "
                    "%.2f s); left below the bound: %d with a free vertex, %d locked (4 boundary vertices) |\n",
          p.sliverAngleBound, r.sliverRounds, r.sliverMovesKept, r.sliverSeconds,
          100.0 * r.sliverSeconds / (total - r.sliverSeconds), total - r.sliverSeconds, r.slivers, r.lockedSlivers);
      }
      std::fflush(stdout);
      if (!historyDir.empty())
      {
        std::ofstream csv(historyDir + "/history_" + name + "_" + kind + "_seed" + std::to_string(p.randomSeed) + ".csv");
        csv << "Iteration,Round,Energy,GradientNorm,ConnectivityChanges,Accepted,Seconds\n";
        for (const odt::IterationRecord& h : r.history)
        {
          csv << h.iteration << "," << h.round << "," << h.energy * energyUnit << ","
              << h.gradientNorm * std::pow(norm.scale, 4) << "," << h.connectivityChanges << "," << h.accepted
              << "," << h.seconds << "\n";
        }
      }
    }
  }
  std::printf("peak memory (max RSS): %.1f MB\n", odt::bench::PeakMemoryMB());
  return 0;
}
