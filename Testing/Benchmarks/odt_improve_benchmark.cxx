// SPDX-License-Identifier: BSD-3-Clause
// odt_improve_benchmark: the mesh-improvement stage (odtImproveMesh.h) after
// global ODT + sliver perturbation, on the shapes of issue 13, with the
// figures the issue asks for: dihedral range, mean radius ratio, tets outside
// the target range, the P1 Poisson errors of the paper's Table 1 (u = xyz,
// u = g on the boundary, on each domain), and the time of the stage with its
// share of the total. It reports; it asserts nothing (timings are noisy on a
// shared machine: compare the ratios within one run).
//
//   odt_improve_benchmark [--case cube|graded|lshape|torus|all] [--rounds M]
//                         [--targets MIN MAX] [--passes P] [--no-sliding]
//                         [--without topological,smoothing,contraction,insertion]
//                         [--cache DIR] [--write DIR]
//
// Cases (all with global ODT, `--rounds` annealing rounds (default 20, the
// paper's), sliver perturbation at 15°, seed 0):
//   cube    Data/cube.vtp, uniform density, 9009 vertices in total (Table 1),
//           the boundary kept (no sliding);
//   graded  Data/cube.vtp remeshed with the Figure 8 density
//           (Data/cube_fig8_density.vti) with the size capped at h ≤ 0.5
//           (MaximumEdgeLength's density floor, odtSizeControl.h), ~3300
//           vertices, sliding on;
//   graded_uncapped  the same without the size cap (a remeshed boundary of
//           ~40 vertices next to a fine interior);
//   lshape  Data/lshape.vtp, uniform, 3000 interior points, boundary kept;
//   torus   Data/torus.vtp, uniform, 3000 interior points, boundary kept.
// --cache DIR keeps the mesh before improvement (DIR/<case>.mesh) and reuses
// it on the next run, so the stage can be measured alone; its ODT time is
// then that of the run that made the file (stored with it).
#include "odtBenchmarkUtilities.h"
#include "odtEnergy.h"
#include "odtImproveMesh.h"
#include "odtMesher.h"
#include "odtPoisson.h"
#include "odtQuality.h"
#include "odtSizeControl.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceRemesher.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace
{

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// The size cap of the graded case (issue 12), in the cube's units.
constexpr double GradedSizeCap = 0.5;
/// Interior points of the graded case: with the ~100 boundary vertices the
/// capped density gives, about issue 12's 3300 vertices.
constexpr int GradedInteriorPoints = 3200;
/// Boundary vertices of the graded case, about (for the density floor).
constexpr int GradedBoundaryPoints = 100;

struct Figures
{
  int vertices = 0, tets = 0;
  double minDihedral = 0, maxDihedral = 0, meanRadiusRatio = 0;
  int outside = 0, below10 = 0, below20 = 0;
  double l2 = std::nan(""), h1 = std::nan("");
  double energy = 0.0;
  bool delaunay = false;
};

Figures Measure(const odt::TetMesh& unitMesh, const std::vector<double>& density, const odt::Normalisation& norm,
  double minTarget, double maxTarget)
{
  Figures f;
  const odt::QualitySummary q = odt::SummarizeQuality(unitMesh);
  f.vertices = q.vertices;
  f.tets = q.tets;
  f.minDihedral = q.minDihedral;
  f.maxDihedral = q.maxDihedral;
  f.meanRadiusRatio = q.meanRadiusRatio;
  f.below10 = q.slivers10;
  f.below20 = q.slivers20;
  f.outside = odt::CountOutsideDihedralRange(unitMesh, minTarget, maxTarget);
  f.energy = odt::MeshEnergy(unitMesh.points, unitMesh.tets, density) * std::pow(norm.scale, 5);
  f.delaunay = odt::IsConstrainedDelaunay(unitMesh);
  odt::TetMesh user = unitMesh;
  for (odt::Vec3& x : user.points)
  {
    x = norm.FromUnit(x);
  }
  const odt::fem::PoissonResult fem = odt::fem::SolvePoisson(user, odt::fem::PaperProblem());
  if (fem.ok)
  {
    f.l2 = fem.l2Error;
    f.h1 = fem.h1Error;
  }
  return f;
}

bool SaveMesh(const std::string& path, const odt::TetMesh& m, const std::vector<double>& density, double seconds)
{
  std::ofstream out(path, std::ios::binary);
  const auto put = [&](const void* p, size_t n) { out.write(static_cast<const char*>(p), n); };
  const long long np = m.points.size(), nt = m.tets.size();
  put(&np, sizeof np);
  put(&nt, sizeof nt);
  put(&m.numberOfBoundaryPoints, sizeof m.numberOfBoundaryPoints);
  put(&seconds, sizeof seconds);
  put(m.points.data(), np * sizeof(odt::Vec3));
  put(m.tets.data(), nt * sizeof(odt::Tetrahedron));
  put(density.data(), np * sizeof(double));
  return static_cast<bool>(out);
}

bool LoadMesh(const std::string& path, odt::TetMesh& m, std::vector<double>& density, double& seconds)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  const auto get = [&](void* p, size_t n) { in.read(static_cast<char*>(p), n); };
  long long np = 0, nt = 0;
  get(&np, sizeof np);
  get(&nt, sizeof nt);
  get(&m.numberOfBoundaryPoints, sizeof m.numberOfBoundaryPoints);
  get(&seconds, sizeof seconds);
  m.points.resize(np);
  m.tets.resize(nt);
  density.resize(np);
  get(m.points.data(), np * sizeof(odt::Vec3));
  get(m.tets.data(), nt * sizeof(odt::Tetrahedron));
  get(density.data(), np * sizeof(double));
  return static_cast<bool>(in);
}

bool WriteMesh(const odt::TetMesh& mesh, const odt::Normalisation& norm, const std::string& path)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const odt::Vec3& x : mesh.points)
  {
    const odt::Vec3 u = norm.FromUnit(x);
    points->InsertNextPoint(u.data());
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  vtkNew<vtkDoubleArray> minAngle, maxAngle, rr;
  minAngle->SetName("MinDihedralAngle");
  maxAngle->SetName("MaxDihedralAngle");
  rr->SetName("RadiusRatio");
  for (const odt::Tetrahedron& t : mesh.tets)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    const odt::TetQuality q =
      odt::ComputeTetQuality(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    minAngle->InsertNextValue(q.minDihedral);
    maxAngle->InsertNextValue(q.maxDihedral);
    rr->InsertNextValue(q.radiusRatio);
  }
  grid->GetCellData()->AddArray(minAngle);
  grid->GetCellData()->AddArray(maxAngle);
  grid->GetCellData()->AddArray(rr);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  return writer->Write() == 1;
}

struct Case
{
  std::string name;
  std::string surface;
  std::string density; ///< empty: uniform
  int totalVertices = 0; ///< 0: use interiorPoints
  int interiorPoints = 0;
  bool remesh = false;
  bool sliding = false;
  bool capped = true; ///< with a density: the size cap of the graded case
};

void PrintRow(const char* label, const Figures& f, const std::string& seconds)
{
  std::printf("| %s | %d | %d | %.2f°–%.2f° | %.4f | %d | %d | %d | %.4e | %.4e | %.6e | %d | %s |\n", label,
    f.vertices, f.tets, f.minDihedral, f.maxDihedral, f.meanRadiusRatio, f.outside, f.below10, f.below20, f.l2,
    f.h1, f.energy, f.delaunay ? 1 : 0, seconds.c_str());
}

int RunCase(const Case& c, int rounds, const odt::ImproveParameters& improve, const std::string& cacheDir,
  const std::string& writeDir)
{
  odt::SurfaceMesh user = odt::bench::ReadSurface(c.surface);
  if (user.points.empty())
  {
    std::fprintf(stderr, "cannot read %s\n", c.surface.c_str());
    return 1;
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
    std::fprintf(stderr, "%s: %s\n", c.surface.c_str(), report.message.c_str());
    return 1;
  }
  odt::UniformDensity uniform;
  std::unique_ptr<odt::DensityField> grid;
  std::unique_ptr<odt::FlooredDensity> floored;
  const odt::DomainSample domain = odt::SampleDomain(boundary);
  vtkNew<vtkXMLImageDataReader> reader;
  const odt::DensityField* rho = &uniform;
  if (!c.density.empty())
  {
    reader->SetFileName(c.density.c_str());
    reader->Update();
    grid = odt::bench::MakeGridDensity(reader->GetOutput(), norm);
    // The cap as odtSizeControl.h makes it (MaximumEdgeLength).
    odt::MesherParameters sizes;
    sizes.numberOfInteriorPoints = c.interiorPoints;
    sizes.maximumEdgeLength = GradedSizeCap / norm.scale;
    const double floor =
      c.capped ? odt::PlanSizes(domain, boundary, *grid, sizes, GradedBoundaryPoints).densityFloor : 0.0;
    floored = std::make_unique<odt::FlooredDensity>(*grid, floor);
    rho = floored.get();
    std::fprintf(stderr, "%s: density floor %.3e (size cap %.2f)\n", c.name.c_str(), floor, GradedSizeCap);
  }
  odt::TetMesh mesh;
  std::vector<double> density;
  double odtSeconds = 0.0;
  const std::string cache = cacheDir.empty() ? std::string() : cacheDir + "/" + c.name + ".mesh";
  if (cache.empty() || !LoadMesh(cache, mesh, density, odtSeconds))
  {
    const auto start = Clock::now();
    if (c.remesh)
    {
      const odt::PowerDensity surfaceDensity(*rho, 0.8);
      odt::SurfaceRemeshParameters remesh;
      remesh.numberOfPoints = odt::MatchingSurfacePoints(domain, boundary, *rho, c.interiorPoints);
      const odt::SurfaceRemeshResult r = odt::RemeshSurface(boundary, surfaceDensity, remesh);
      if (!r.error.empty())
      {
        std::fprintf(stderr, "%s: remeshing failed: %s\n", c.name.c_str(), r.error.c_str());
        return 1;
      }
      boundary = r.surface;
    }
    odt::MesherParameters p;
    p.optimizer = odt::Optimizer::GlobalODT;
    p.globalRounds = rounds;
    p.sliverPerturbation = true;
    p.sliverAngleBound = 15.0;
    p.qualityImprovement = false; // run below, on its own, to be measured
    p.numberOfInteriorPoints =
      c.totalVertices > 0 ? c.totalVertices - static_cast<int>(boundary.points.size()) : c.interiorPoints;
    odt::MesherResult r;
    odt::GenerateMesh(boundary, *rho, p, r);
    if (!r.error.empty())
    {
      std::fprintf(stderr, "%s: %s\n", c.name.c_str(), r.error.c_str());
      return 1;
    }
    odtSeconds = Seconds(start);
    std::fprintf(stderr, "%s: sliver perturbation: %d rounds, %d moves kept; left below 15°: %d with a free vertex, "
                         "%d locked\n", c.name.c_str(), r.sliverRounds, r.sliverMovesKept, r.slivers, r.lockedSlivers);
    mesh = std::move(r.mesh);
    density = std::move(r.density);
    if (!cache.empty())
    {
      SaveMesh(cache, mesh, density, odtSeconds);
    }
  }
  const Figures before = Measure(mesh, density, norm, improve.minimumDihedralTarget, improve.maximumDihedralTarget);
  odt::ImproveParameters parameters = improve;
  parameters.boundaryVertexSliding = improve.boundaryVertexSliding && c.sliding;
  const double volumeBefore = odt::SummarizeQuality(mesh).totalVolume;
  const odt::ImproveOutcome o = odt::ImproveMesh(mesh, density, *rho, parameters);
  const Figures after = Measure(mesh, density, norm, improve.minimumDihedralTarget, improve.maximumDihedralTarget);
  const double volumeAfter = odt::SummarizeQuality(mesh).totalVolume;

  std::printf("\n### %s (%s%s%s, boundary %s%s)\n\n", c.name.c_str(), c.surface.c_str(),
    c.density.empty() ? ", uniform" : ", density ", c.density.c_str(), c.remesh ? "remeshed" : "kept",
    parameters.boundaryVertexSliding ? ", sliding" : "");
  std::printf("| mesh | vertices | tets | dihedral | avg RR | outside [%g°, %g°] | <10° | <20° | L2 | H1 | "
              "ODT energy | Delaunay | time (s) |\n",
    improve.minimumDihedralTarget, improve.maximumDihedralTarget);
  std::printf("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f", odtSeconds);
  PrintRow("global ODT + sliver 15°", before, buffer);
  std::snprintf(buffer, sizeof buffer, "+%.1f (%.0f%% of the total)", o.seconds,
    100.0 * o.seconds / (odtSeconds + o.seconds));
  PrintRow("+ improvement", after, buffer);
  std::printf("\noperations kept: %d edge removals, %d multi-face removals, %d smoothings (+%d boundary), %d "
              "contractions, %d insertions, %d relaxation moves; %d passes, stop: %s; volume %.15g -> %.15g (rel. "
              "change %.1e)\n",
    o.edgeRemovals, o.faceRemovals, o.smoothings, o.boundarySmoothings, o.contractions, o.insertions,
    o.relaxationMoves, o.passes,
    o.reason == odt::StopReason::Stalled ? "no progress in the last pass" : odt::ToString(o.reason), volumeBefore,
    volumeAfter, std::abs(volumeAfter - volumeBefore) / volumeBefore);
  std::printf("\n| pass | objective | worst quality | dihedral | outside | operations |\n"
              "|---:|---|---:|---|---:|---:|\n");
  for (const odt::ImprovePassRecord& r : o.history)
  {
    std::printf("| %d | %s | %.4f | %.2f°–%.2f° | %d | %d |\n", r.pass,
      r.objective == 0 ? "min sine" : r.objective == 1 ? "biased" : "ODT relaxation",
      r.worstQuality, r.minDihedral, r.maxDihedral, r.outside, r.operations);
  }
  std::fflush(stdout);
  if (!writeDir.empty())
  {
    WriteMesh(mesh, norm, writeDir + "/" + c.name + "_improved.vtu");
  }
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  std::string which = "all", cacheDir, writeDir;
  int rounds = 20;
  odt::ImproveParameters improve;
  improve.boundaryVertexSliding = true; // where the case's boundary was remeshed
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "odt_improve_benchmark: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--case")
      which = value();
    else if (a == "--rounds")
      rounds = std::stoi(value());
    else if (a == "--targets")
    {
      improve.minimumDihedralTarget = std::stod(value());
      improve.maximumDihedralTarget = std::stod(value());
    }
    else if (a == "--passes")
      improve.passes = std::stoi(value());
    else if (a == "--no-sliding")
      improve.boundaryVertexSliding = false;
    else if (a == "--without")
    {
      // A comma-separated list of operations to leave out, for ablations:
      // topological, smoothing, contraction, insertion.
      const std::string list = value();
      improve.topological = list.find("topological") == std::string::npos;
      improve.smoothing = list.find("smoothing") == std::string::npos;
      improve.contraction = list.find("contraction") == std::string::npos;
      improve.insertion = list.find("insertion") == std::string::npos;
    }
    else if (a == "--cache")
      cacheDir = value();
    else if (a == "--write")
      writeDir = value();
    else
    {
      std::fprintf(stderr, "odt_improve_benchmark: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (const std::string why = improve.check(); !why.empty())
  {
    std::fprintf(stderr, "odt_improve_benchmark: %s\n", why.c_str());
    return 2;
  }
  const std::string data = ODT_DATA_DIR;
  const std::vector<Case> cases = {
    { "cube", data + "/cube.vtp", "", 9009, 0, false, false },
    { "graded", data + "/cube.vtp", data + "/cube_fig8_density.vti", 0, GradedInteriorPoints, true, true },
    // The same without the size cap: the remeshed boundary gets ~40
    // vertices (the density is ~1e-6 of its peak there), the hard case.
    { "graded_uncapped", data + "/cube.vtp", data + "/cube_fig8_density.vti", 0, GradedInteriorPoints, true, true,
      false },
    { "lshape", data + "/lshape.vtp", "", 0, 3000, false, false },
    { "torus", data + "/torus.vtp", "", 0, 3000, false, false },
  };
  int status = 0;
  for (const Case& c : cases)
  {
    if (which == "all" || which == c.name)
    {
      status |= RunCase(c, rounds, improve, cacheDir, writeDir);
    }
  }
  std::printf("\npeak memory (max RSS): %.1f MB\n", odt::bench::PeakMemoryMB());
  return status;
}
