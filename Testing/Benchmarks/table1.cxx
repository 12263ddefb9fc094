// SPDX-License-Identifier: BSD-3-Clause
// odt_table1: the paper's Table 1 (section 5.4) reproduced in one run, printed
// as Markdown on stdout (progress goes to stderr).
//
//   odt_table1 [--vertices N] [--rounds M] [--graded-only | --uniform-only]
//              [--write-meshes DIR]
//
//   --vertices N        total vertex count of the uniform table (default 9009,
//                       the paper's); the graded table uses 4000·N/9009.
//   --rounds M          annealing rounds of the global ODT rows (default 20).
//   --graded-only       only the graded table; --uniform-only: only Table 1.
//   --write-meshes DIR  write every mesh as DIR/<slug>.vtu (inline binary, with
//                       cell arrays RadiusRatio, MinDihedralAngle,
//                       MaxDihedralAngle) for the picture script.
//
// Uniform table (the cube (-1,1)^3, ρ ≡ 1, the same vertex count in every row,
// within 1%): a structured mesh (odt::fem::CentredStructuredCube), TetGen 1.5's
// own quality mesher on the bare cube PLC (8 corners, 6 squares) with the
// volume bound tuned to the vertex count, the same followed by TetGen's mesh
// optimisation at its highest level, our mesher (odt::GenerateMesh on
// Data/cube.vtp) with the L-BFGS and the global optimiser, with and without
// sliver perturbation, then with the quality improvement (odtImproveMesh.h),
// on the boundary as given and remeshed first (the mesher's default mode,
// the same total vertex count), and Gmsh when a `gmsh` executable is on PATH. Columns:
// the quality summary (odt::SummarizeQuality), the meshing time, and the L2 /
// H1 errors of the P1 solution of the paper's Poisson problem u = xyz
// (odt::fem::SolvePoisson). The paper's own numbers follow as a separate,
// clearly labelled reference block: they are not recomputed here.
//
// Graded table: the paper's Figure 8 density (Data/cube_fig8_density.vti) on
// the coarse cube (Data/cube_coarse.vtp), ODT rows plus an ungraded TetGen
// mesh with the same vertex count as the contrast, with two density-fit
// figures (see DensityFit()).
//
// Exit status 1 when any row that should exist failed to produce a mesh, a
// finite FEM error or finite density-fit figures (a skipped Gmsh row is not a
// failure): the ctest bench.table1_reduced runs this at 400 vertices so the
// program cannot rot. Timings are reported, never checked.
#include "odtBenchmarkUtilities.h"
#include "odtMesher.h"
#include "odtMeshFiles.h"
#include "odtPoisson.h"
#include "odtConstants.h"
#include "odtQuality.h"
#include "odtSizeControl.h"
#include "odtStructuredCube.h"
#include "odtSurfaceRemesher.h"
#include "odtSurfaceCheck.h"
#include "odtTriangulator.h"

#define TETLIBRARY
#include <tetgen.h>

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace
{

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

constexpr int PaperVertices = 9009;
constexpr int PaperGradedVertices = 4000;

/// One row of either table. Meshes are in user coordinates (the cube (-1,1)^3).
struct Row
{
  Row(std::string m, std::string s)
    : method(std::move(m))
    , slug(std::move(s))
  {
  }
  std::string method;
  std::string slug; ///< file name of --write-meshes, without .vtu
  bool ok = false;
  std::string error;
  odt::TetMesh mesh;
  double seconds = 0.0;
  odt::QualitySummary quality;
  double l2 = std::nan(""), h1 = std::nan(""); ///< uniform table
  double cv = std::nan(""), slope = std::nan(""); ///< graded table
};

// ---------------------------------------------------------------------------
// Machine information, so that the times can be read next to the paper's
// (a 2.66 GHz laptop of 2012, one core).

std::string CpuModel()
{
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
  {
    if (line.rfind("model name", 0) == 0)
    {
      const size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

std::string Now()
{
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M:%S %Z", std::localtime(&t));
  return buffer;
}

// ---------------------------------------------------------------------------
// Mesh helpers.

/// Reorders the points so that the boundary vertices (those of the faces of
/// one tetrahedron, odt::fem::BoundaryNodes) come first, as odt::TetMesh
/// promises, and drops points used by no tetrahedron. For the meshes made by
/// other programs (TetGen, Gmsh), whose numbering follows their own rules.
void BoundaryFirst(odt::TetMesh& mesh)
{
  const std::vector<int> boundary = odt::fem::BoundaryNodes(mesh);
  std::vector<char> used(mesh.points.size(), 0), onBoundary(mesh.points.size(), 0);
  for (const odt::Tetrahedron& t : mesh.tets)
  {
    for (int v : t)
    {
      used[v] = 1;
    }
  }
  for (int v : boundary)
  {
    onBoundary[v] = 1;
  }
  std::vector<int> map(mesh.points.size(), -1);
  std::vector<odt::Vec3> points;
  points.reserve(mesh.points.size());
  for (int pass = 0; pass < 2; ++pass)
  {
    for (size_t i = 0; i < mesh.points.size(); ++i)
    {
      if (used[i] && onBoundary[i] == (pass == 0))
      {
        map[i] = static_cast<int>(points.size());
        points.push_back(mesh.points[i]);
      }
    }
    if (pass == 0)
    {
      mesh.numberOfBoundaryPoints = static_cast<int>(points.size());
    }
  }
  for (odt::Tetrahedron& t : mesh.tets)
  {
    for (int& v : t)
    {
      v = map[v];
    }
  }
  mesh.points = std::move(points);
}

/// Makes every tetrahedron positively oriented (the odt::TetMesh convention
/// SolvePoisson and the VTK output rely on); TetGen and Gmsh use the other.
void OrientPositively(odt::TetMesh& mesh)
{
  for (odt::Tetrahedron& t : mesh.tets)
  {
    const odt::Vec3& p0 = mesh.points[t[0]];
    if ((mesh.points[t[1]] - p0).dot((mesh.points[t[2]] - p0).cross(mesh.points[t[3]] - p0)) < 0.0)
    {
      std::swap(t[2], t[3]);
    }
  }
}

/// DIR/<slug>.vtu, inline binary (never appended: the picture script and
/// Data/'s conventions read inline data), with the per-tet quality arrays.
bool WriteMesh(const odt::TetMesh& mesh, const std::string& path)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(mesh.tets.size()));
  vtkNew<vtkDoubleArray> rr, minAngle, maxAngle;
  rr->SetName("RadiusRatio");
  minAngle->SetName("MinDihedralAngle");
  maxAngle->SetName("MaxDihedralAngle");
  for (vtkDoubleArray* a : { rr.Get(), minAngle.Get(), maxAngle.Get() })
  {
    a->SetNumberOfTuples(static_cast<vtkIdType>(mesh.tets.size()));
  }
  for (size_t c = 0; c < mesh.tets.size(); ++c)
  {
    const odt::Tetrahedron& t = mesh.tets[c];
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    const odt::TetQuality q =
      odt::ComputeTetQuality(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    rr->SetValue(static_cast<vtkIdType>(c), q.radiusRatio);
    minAngle->SetValue(static_cast<vtkIdType>(c), q.minDihedral);
    maxAngle->SetValue(static_cast<vtkIdType>(c), q.maxDihedral);
  }
  grid->GetCellData()->AddArray(rr);
  grid->GetCellData()->AddArray(minAngle);
  grid->GetCellData()->AddArray(maxAngle);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  return writer->Write() == 1;
}

// ---------------------------------------------------------------------------
// TetGen on the bare cube PLC.

/// TetGen 1.5's quality mesher on the cube (-1,1)^3 given as a PLC of its 8
/// corners and 6 square facets (not our triangulated surface: TetGen places
/// its own boundary vertices, which is what the paper's row measures).
/// `switches` are passed to tetrahedralize() as they are.
bool TetGenCube(const std::string& switches, odt::TetMesh& mesh, double& seconds, std::string& error)
{
  static const double corners[8][3] = { { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 }, { -1, -1, 1 },
    { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 } };
  static const int squares[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 },
    { 2, 3, 7, 6 }, { 3, 0, 4, 7 } };
  // tetgenio's destructor frees these lists with delete[].
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = 8;
  in.pointlist = new REAL[24];
  for (int i = 0; i < 8; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      in.pointlist[3 * i + k] = corners[i][k];
    }
  }
  in.numberoffacets = 6;
  in.facetlist = new tetgenio::facet[6];
  for (int f = 0; f < 6; ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    facet.numberofholes = 0;
    facet.holelist = nullptr;
    facet.polygonlist[0].numberofvertices = 4;
    facet.polygonlist[0].vertexlist = new int[4];
    for (int k = 0; k < 4; ++k)
    {
      facet.polygonlist[0].vertexlist[k] = squares[f][k];
    }
  }
  std::vector<char> buffer(switches.begin(), switches.end());
  buffer.push_back('\0');
  const auto start = Clock::now();
  try
  {
    tetrahedralize(buffer.data(), &in, &out);
  }
  catch (int code) // terminatetetgen() throws its exit code
  {
    error = odt::TetGenErrorMessage(code);
    return false;
  }
  catch (const std::exception& e)
  {
    error = std::string("TetGen failed: ") + e.what();
    return false;
  }
  seconds = Seconds(start);
  if (out.numberoftetrahedra <= 0 || out.numberofcorners < 4)
  {
    error = "TetGen produced no tetrahedra";
    return false;
  }
  mesh = odt::TetMesh();
  mesh.points.reserve(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
  {
    mesh.points.emplace_back(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  }
  mesh.tets.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    for (int k = 0; k < 4; ++k)
    {
      mesh.tets[t][k] = out.tetrahedronlist[out.numberofcorners * t + k] - out.firstnumber;
    }
  }
  OrientPositively(mesh);
  BoundaryFirst(mesh);
  return true;
}

// ---------------------------------------------------------------------------
// Tuning a size parameter (TetGen's volume bound, Gmsh's element size) to a
// vertex count.

struct Tuned
{
  bool ok = false;
  std::string error;
  double parameter = 0.0; ///< the value the returned mesh was made with
  int runs = 0;
  odt::TetMesh mesh;
  double seconds = 0.0; ///< time of the run that made `mesh`
};

/// A mesher run at a size parameter: fills mesh and seconds, or error.
using SizedMesher = std::function<bool(double, odt::TetMesh&, double&, std::string&)>;

/**
 * Finds p with |vertices(p) − target| ≤ 1% of target. The count falls with p
 * like p^slope (slope −1 for a volume bound, −3 for a length), so the search
 * is on log p against log count: secant steps (the initial slope until two
 * samples exist, and whenever the sampled slope is not clearly negative, as
 * when the count saturates), kept inside the bracket found so far by
 * bisection, and limited to about a factor 4 of the count per step. The count is a step
 * function of p (at small sizes it jumps by ~75%, as TetGen halves the cube's
 * edges), so the search stops after `maxRuns` runs or when the bracket has
 * shrunk onto such a jump, and returns the closest mesh seen.
 */
Tuned TuneVertexCount(
  const SizedMesher& run, double p0, double slope, int target, const char* label, int maxRuns = 16)
{
  Tuned best;
  double bestMiss = 1e300;
  double lo = -1e300, hi = 1e300; // log p with too many vertices / too few
  double x = std::log(p0), xPrev = 0.0, fPrev = 0.0;
  bool havePrev = false;
  const double tolerance = 0.01 * target;
  for (int r = 1; r <= maxRuns; ++r)
  {
    odt::TetMesh mesh;
    double seconds = 0.0;
    std::string error;
    const double p = std::exp(x);
    if (!run(p, mesh, seconds, error))
    {
      best.error = error;
      best.runs = r;
      return best.ok ? best : Tuned{ false, error, p, r, {}, 0.0 };
    }
    const int n = static_cast<int>(mesh.points.size());
    std::fprintf(stderr, "  %s run %d: parameter %.6g -> %d vertices\n", label, r, p, n);
    const double miss = std::abs(n - target);
    if (miss < bestMiss)
    {
      bestMiss = miss;
      best.ok = true;
      best.parameter = p;
      best.mesh = std::move(mesh);
      best.seconds = seconds;
    }
    best.runs = r;
    if (miss <= tolerance)
    {
      break;
    }
    const double f = std::log(static_cast<double>(n) / target);
    if (f > 0.0)
    {
      lo = std::max(lo, x);
    }
    else
    {
      hi = std::min(hi, x);
    }
    if (hi - lo < 1e-4)
    {
      break; // the count jumps over the target: no p between hits it
    }
    double s = slope;
    if (havePrev && x != xPrev)
    {
      const double sampled = (f - fPrev) / (x - xPrev);
      if (sampled < 0.25 * slope) // clearly falling, not a saturated count
      {
        s = sampled;
      }
    }
    double next = x - f / s;
    const double maxStep = std::log(4.0) / std::abs(slope); // at most ~4 times the count per step
    next = std::clamp(next, x - maxStep, x + maxStep);
    if (lo > -1e300 && hi < 1e300 && (next <= lo || next >= hi))
    {
      next = 0.5 * (lo + hi);
    }
    xPrev = x;
    fPrev = f;
    havePrev = true;
    x = next;
  }
  return best;
}

// ---------------------------------------------------------------------------
// Gmsh, when installed.

bool GmshInstalled()
{
  return std::system("command -v gmsh >/dev/null 2>&1") == 0;
}

/// The nodes and the 4-node tetrahedra of a Gmsh ASCII .msh file (the
/// core's reader, odtMeshFiles.h), positively oriented, boundary first.
bool ReadMsh2(const std::string& path, odt::TetMesh& mesh, std::string& error)
{
  odt::MeshFile file;
  error = odt::ReadGmsh(path, file);
  if (error.empty() && file.tets.empty())
  {
    error = "no tetrahedra in " + path;
  }
  if (!error.empty())
  {
    return false;
  }
  mesh = odt::TetMesh{ file.points, file.tets, 0 };
  OrientPositively(mesh);
  BoundaryFirst(mesh); // also drops the nodes of no tetrahedron
  return true;
}

/// Gmsh's default 3D mesher on an OpenCASCADE box (-1,1)^3 with a uniform
/// element size h. The time is that of the whole gmsh process.
bool GmshCube(const std::string& dir, double h, odt::TetMesh& mesh, double& seconds, std::string& error)
{
  const std::string geo = dir + "/cube.geo", msh = dir + "/cube.msh";
  {
    std::ofstream out(geo);
    out << "SetFactory(\"OpenCASCADE\");\n"
        << "Box(1) = {-1, -1, -1, 2, 2, 2};\n"
        << "Mesh.CharacteristicLengthMin = " << h << ";\n"
        << "Mesh.CharacteristicLengthMax = " << h << ";\n"
        << "Mesh.Binary = 0;\n";
  }
  const std::string command = "gmsh \"" + geo + "\" -3 -format msh2 -o \"" + msh + "\" > \"" + dir + "/gmsh.log\" 2>&1";
  const auto start = Clock::now();
  const int status = std::system(command.c_str());
  seconds = Seconds(start);
  if (status != 0)
  {
    error = "gmsh failed (see " + dir + "/gmsh.log)";
    return false;
  }
  return ReadMsh2(msh, mesh, error);
}

// ---------------------------------------------------------------------------
// Our mesher.

struct Domain
{
  std::string path;
  odt::SurfaceMesh boundary; ///< normalised, checked and oriented
  odt::Normalisation norm;
  std::string error;
};

Domain LoadDomain(const std::string& path)
{
  Domain d;
  d.path = path;
  odt::SurfaceMesh user = odt::bench::ReadSurface(path);
  if (user.points.empty())
  {
    d.error = "cannot read " + path;
    return d;
  }
  d.norm = odt::Normalisation::FromPoints(user.points);
  d.boundary = user;
  for (odt::Vec3& p : d.boundary.points)
  {
    p = d.norm.ToUnit(p);
  }
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(d.boundary);
  if (!report.ok)
  {
    d.error = path + ": " + report.message;
  }
  return d;
}

/**
 * `domain` with its boundary remeshed first (paper Algorithm 1 step 1, as
 * vtkODTMesher does by default): ρ_s = ρ^(4/5), the boundary vertex count
 * matched to the interior at `totalVertices` vertices in all (N_s =
 * MatchingSurfacePoints(N − N_s), a few fixed-point steps). `seconds`: the
 * time of the remeshing, part of the rows' time.
 */
Domain RemeshedDomain(const Domain& domain, const odt::DensityField& density, int totalVertices, double& seconds)
{
  const auto start = Clock::now();
  Domain remeshed = domain;
  remeshed.path += " (boundary remeshed)";
  const odt::DomainSample sample = odt::SampleDomain(domain.boundary);
  int surfacePoints = static_cast<int>(domain.boundary.points.size());
  for (int step = 0; step < 4; ++step)
  {
    surfacePoints =
      odt::MatchingSurfacePoints(sample, domain.boundary, density, std::max(1, totalVertices - surfacePoints));
  }
  const odt::PowerDensity surfaceDensity(density, odt::SurfaceDensityExponent);
  odt::SurfaceRemeshParameters parameters;
  parameters.numberOfPoints = std::max(4, surfacePoints);
  const odt::SurfaceRemeshResult r = odt::RemeshSurface(domain.boundary, surfaceDensity, parameters);
  remeshed.error = r.error.empty() ? sample.error : "remeshing: " + r.error;
  remeshed.boundary = r.surface;
  seconds = Seconds(start);
  return remeshed;
}

/// odt::GenerateMesh with `totalVertices` − boundary interior points, the
/// mesh mapped back to user coordinates (the FEM problem lives on (-1,1)^3).
bool RunODT(const Domain& domain, const odt::DensityField& density, odt::MesherParameters p, int totalVertices,
  odt::TetMesh& mesh, double& seconds, std::string& error)
{
  p.numberOfInteriorPoints = totalVertices - static_cast<int>(domain.boundary.points.size());
  p.randomSeed = 0;
  odt::MesherResult r;
  const auto start = Clock::now();
  odt::GenerateMesh(domain.boundary, density, p, r);
  seconds = Seconds(start);
  if (!r.error.empty())
  {
    error = r.error;
    return false;
  }
  mesh = std::move(r.mesh);
  for (odt::Vec3& x : mesh.points)
  {
    x = domain.norm.FromUnit(x);
  }
  return true;
}

/// One of our rows: an optimiser, then sliver perturbation at `sliver`
/// degrees (0: none), then the quality improvement when `improve`, on the
/// boundary as given or remeshed.
struct OdtRowSpec
{
  const char* method;
  const char* slug;
  odt::Optimizer optimizer;
  double sliver;
  bool improve = false;
  bool remeshed = false;
};

/// `remeshed`: the domain with its boundary remeshed, made in `remeshSeconds`.
Row RunOdtRow(const OdtRowSpec& spec, const Domain& kept, const Domain& remeshed, double remeshSeconds,
  const odt::DensityField& density, int rounds, int totalVertices)
{
  Row row{ spec.method, spec.slug };
  const Domain& domain = spec.remeshed ? remeshed : kept;
  if (!domain.error.empty())
  {
    row.error = domain.error;
    return row;
  }
  odt::MesherParameters p;
  p.optimizer = spec.optimizer;
  p.globalRounds = rounds;
  p.sliverPerturbation = spec.sliver > 0.0;
  if (p.sliverPerturbation)
  {
    p.sliverAngleBound = spec.sliver;
  }
  p.qualityImprovement = spec.improve;
  row.ok = RunODT(domain, density, p, totalVertices, row.mesh, row.seconds, row.error);
  row.seconds += spec.remeshed ? remeshSeconds : 0.0;
  return row;
}

// ---------------------------------------------------------------------------
// Figures.

/**
 * How well a mesh follows ρ, for the graded table (ρ evaluated at the tet
 * centroids through the mesher's own density adaptor, MakeGridDensity):
 * - cv: std/mean over the tets of |τ|·ρ(c_τ)^(3/5). The ODT optimum has edge
 *   lengths ∝ ρ^(−1/5), i.e. |τ| ∝ ρ^(−3/5): the product is equidistributed,
 *   so lower is better (0 for a perfect fit);
 * - slope: least-squares slope of log(mean edge length) against log ρ(c_τ);
 *   theory −1/5, a uniform mesh gives about 0.
 */
void DensityFit(const odt::TetMesh& mesh, const odt::DensityField& rho, const odt::Normalisation& norm,
  double& cv, double& slope)
{
  double sw = 0.0, sww = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  const double n = static_cast<double>(mesh.tets.size());
  for (const odt::Tetrahedron& t : mesh.tets)
  {
    const odt::Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]], &d = mesh.points[t[3]];
    const double volume = std::abs((b - a).dot((c - a).cross(d - a))) / 6.0;
    const double density = rho.Evaluate(norm.ToUnit(0.25 * (a + b + c + d)));
    const double w = volume * std::pow(density, 0.6);
    const double edge =
      ((b - a).norm() + (c - a).norm() + (d - a).norm() + (c - b).norm() + (d - b).norm() + (d - c).norm()) / 6.0;
    const double x = std::log(density), y = std::log(edge);
    sw += w;
    sww += w * w;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double mean = sw / n;
  cv = std::sqrt(std::max(0.0, sww / n - mean * mean)) / mean;
  const double varX = sxx / n - (sx / n) * (sx / n);
  slope = varX > 0.0 ? (sxy / n - (sx / n) * (sy / n)) / varX : std::nan("");
}

/// The footnote on the 1% vertex-count requirement.
void PrintCountCheck(const std::vector<std::string>& missed)
{
  if (missed.empty())
  {
    std::printf("- Vertex counts: every row within 1%% of the target.\n\n");
    return;
  }
  std::printf("- Vertex counts outside 1%% of the target (TetGen's count jumps with V at small sizes, the "
              "structured count is (n+1)³ + n³):\n");
  for (const std::string& m : missed)
  {
    std::printf("  - %s\n", m.c_str());
  }
  std::printf("\n");
}

std::string Fixed(double v, int digits)
{
  if (!std::isfinite(v))
  {
    return "–";
  }
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

std::string Sci(double v)
{
  if (!std::isfinite(v))
  {
    return "–";
  }
  char b[64];
  std::snprintf(b, sizeof(b), "%.3e", v);
  return b;
}

/// The CentredStructuredCube resolution whose vertex count (n+1)^3 + n^3 is
/// closest to `target` (n = 16 gives exactly the paper's 9009).
int StructuredResolution(int target)
{
  int best = 1;
  for (int n = 1; n < 200; ++n)
  {
    const long count = static_cast<long>(n + 1) * (n + 1) * (n + 1) + static_cast<long>(n) * n * n;
    const long bestCount = static_cast<long>(best + 1) * (best + 1) * (best + 1) + static_cast<long>(best) * best * best;
    if (std::abs(count - target) < std::abs(bestCount - target))
    {
      best = n;
    }
  }
  return best;
}

/// A surface needs room for its interior: at least half as many interior
/// points as boundary vertices (the paper's setting has 6607 for 2402).
int MinimumTotal(const Domain& d)
{
  const int b = static_cast<int>(d.boundary.points.size());
  return b + (b + 1) / 2;
}

} // namespace

int main(int argc, char* argv[])
{
  int vertices = PaperVertices, rounds = 20;
  bool uniformTable = true, gradedTable = true;
  std::string meshDir;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "odt_table1: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--vertices")
      vertices = std::stoi(value());
    else if (a == "--rounds")
      rounds = std::stoi(value());
    else if (a == "--graded-only")
      uniformTable = false;
    else if (a == "--uniform-only")
      gradedTable = false;
    else if (a == "--write-meshes")
      meshDir = value();
    else
    {
      std::fprintf(stderr,
        "odt_table1: unknown option %s\nusage: odt_table1 [--vertices N] [--rounds M] [--graded-only | "
        "--uniform-only] [--write-meshes DIR]\n",
        a.c_str());
      return 2;
    }
  }
  if (!uniformTable && !gradedTable)
  {
    std::fprintf(stderr, "odt_table1: --graded-only and --uniform-only exclude each other\n");
    return 2;
  }
  if (vertices < 50 || rounds < 0)
  {
    std::fprintf(stderr, "odt_table1: --vertices must be >= 50 and --rounds >= 0\n");
    return 2;
  }
  if (!meshDir.empty())
  {
    std::error_code ec;
    std::filesystem::create_directories(meshDir, ec);
    if (ec)
    {
      std::fprintf(stderr, "odt_table1: cannot create %s: %s\n", meshDir.c_str(), ec.message().c_str());
      return 2;
    }
  }
  const auto runStart = Clock::now();
  const std::string data = ODT_DATA_DIR;
  int failures = 0;
  std::vector<std::string> missedCounts;

  // Fills the quality figures, writes the mesh, and counts the failures.
  const auto finish = [&](Row& row, int target) {
    if (row.ok)
    {
      row.quality = odt::SummarizeQuality(row.mesh);
      if (row.quality.nonPositive > 0)
      {
        row.ok = false;
        row.error = std::to_string(row.quality.nonPositive) + " tetrahedra of non-positive volume";
      }
    }
    if (!row.ok)
    {
      ++failures;
      std::fprintf(stderr, "odt_table1: %s failed: %s\n", row.method.c_str(), row.error.c_str());
      return;
    }
    if (std::abs(row.quality.vertices - target) > 0.01 * target)
    {
      missedCounts.push_back(row.method + " (" + std::to_string(row.quality.vertices) + ")");
    }
    if (!meshDir.empty() && !WriteMesh(row.mesh, meshDir + "/" + row.slug + ".vtu"))
    {
      std::fprintf(stderr, "odt_table1: could not write %s/%s.vtu\n", meshDir.c_str(), row.slug.c_str());
      ++failures;
    }
  };
  const auto status = [&](const Row& row) {
    return row.ok ? std::string() : " **failed: " + row.error + "**";
  };

  std::printf("# Table 1 of Chen, Wang, Levy, Liu, Sun (2014), section 5.4: reproduction by odt_table1\n\n");
  std::printf("- machine: %ld cores (nproc), %s\n", sysconf(_SC_NPROCESSORS_ONLN), CpuModel().c_str());
  std::printf("- date: %s\n", Now().c_str());
  std::printf("- options: --vertices %d --rounds %d%s%s\n\n", vertices, rounds,
    uniformTable ? "" : " --graded-only", gradedTable ? "" : " --uniform-only");
  std::fflush(stdout);

  // ------------------------------------------------------------------ Table 1
  if (uniformTable)
  {
    // The fine cube (2402 boundary vertices, the paper's setting) unless the
    // requested count leaves it too few interior points (the reduced test).
    Domain domain = LoadDomain(data + "/cube.vtp");
    if (domain.error.empty() && vertices < MinimumTotal(domain))
    {
      domain = LoadDomain(data + "/cube_coarse.vtp");
    }
    if (!domain.error.empty())
    {
      std::fprintf(stderr, "odt_table1: %s\n", domain.error.c_str());
      return 1;
    }
    const int target = std::max(vertices, MinimumTotal(domain));
    const int nb = static_cast<int>(domain.boundary.points.size());
    std::printf("## Uniform density: the cube (−1,1)³ with %d vertices\n\n", target);
    if (target != vertices)
    {
      std::printf("(raised from %d: %s has %d boundary vertices and needs at least half as many inside)\n\n",
        vertices, domain.path.c_str(), nb);
    }
    std::vector<Row> rows;

    // 1. Structured.
    {
      Row row{ "Structured", "structured" };
      const int n = StructuredResolution(target);
      std::fprintf(stderr, "odt_table1: Structured (n = %d)\n", n);
      const auto start = Clock::now();
      row.mesh = odt::fem::CentredStructuredCube(n);
      row.seconds = Seconds(start);
      row.ok = !row.mesh.tets.empty();
      row.error = "empty mesh";
      rows.push_back(std::move(row));
      finish(rows.back(), target);
    }

    // 2, 3. TetGen, volume bound tuned to the vertex count. -O10/7 as the
    // brief writes it is not valid for TetGen 1.5: its parser reads one digit
    // of level (so "-O10/7" is level 1 followed by unknown switches "0", "/"
    // and "7"); the highest level is 9, the full scheme 7 (flips, smoothing,
    // vertex insertion/deletion).
    std::vector<std::string> tetgenNotes;
    for (const auto& [method, slug, extra] : { std::tuple<std::string, std::string, std::string>{
                                                 "TetGen -pq1.414aV", "tetgen", "" },
           std::tuple<std::string, std::string, std::string>{ "TetGen -pq1.414aV -O9/7", "tetgen_O", "O9/7" } })
    {
      Row row{ method, slug };
      std::fprintf(stderr, "odt_table1: %s\n", method.c_str());
      const SizedMesher run = [extra = extra](double v, odt::TetMesh& m, double& s, std::string& e) {
        char switches[128];
        std::snprintf(switches, sizeof(switches), "pq1.414a%.6e%sQ", v, extra.c_str());
        return TetGenCube(switches, m, s, e);
      };
      // About 4/N: 4044 vertices at V = 0.001 on this cube.
      const Tuned tuned = TuneVertexCount(run, 4.0 / target, -1.0, target, method.c_str());
      row.ok = tuned.ok;
      row.error = tuned.error;
      row.mesh = tuned.mesh;
      row.seconds = tuned.seconds;
      char note[256];
      std::snprintf(note, sizeof(note), "%s: tuned V = %.4e (switches `pq1.414a%.4e%sQ`, %d TetGen runs)",
        method.c_str(), tuned.parameter, tuned.parameter, extra.c_str(), tuned.runs);
      tetgenNotes.push_back(note);
      std::fprintf(stderr, "  %s\n", note);
      rows.push_back(std::move(row));
      finish(rows.back(), target);
    }

    // 4-7. Ours.
    const odt::UniformDensity uniform;
    const OdtRowSpec odtRows[] = { { "ODT L-BFGS", "odt_lbfgs", odt::Optimizer::LBFGS, 0.0 },
      { "ODT global", "odt_global", odt::Optimizer::GlobalODT, 0.0 },
      { "ODT global + sliver 15°", "odt_global_sliver15", odt::Optimizer::GlobalODT, 15.0 },
      { "ODT global + sliver 20°", "odt_global_sliver20", odt::Optimizer::GlobalODT, 20.0 },
      { "ODT global + sliver 15° + improvement", "odt_global_sliver15_improved", odt::Optimizer::GlobalODT, 15.0,
        true },
      { "ODT global, boundary remeshed", "odt_global_remeshed", odt::Optimizer::GlobalODT, 0.0, false, true },
      { "ODT global + sliver 15°, boundary remeshed", "odt_global_sliver15_remeshed", odt::Optimizer::GlobalODT,
        15.0, false, true },
      { "ODT global + sliver 15° + improvement, boundary remeshed (the defaults)",
        "odt_global_sliver15_improved_remeshed", odt::Optimizer::GlobalODT, 15.0, true, true } };
    std::fprintf(stderr, "odt_table1: remeshing the boundary\n");
    double remeshSeconds = 0.0;
    const Domain remeshed = RemeshedDomain(domain, uniform, target, remeshSeconds);
    for (const OdtRowSpec& o : odtRows)
    {
      std::fprintf(stderr, "odt_table1: %s\n", o.method);
      rows.push_back(RunOdtRow(o, domain, remeshed, remeshSeconds, uniform, rounds, target));
      finish(rows.back(), target);
    }

    // 8. Gmsh.
    bool gmsh = GmshInstalled();
    std::string gmshNote = "Gmsh: not installed, row skipped.";
    if (gmsh)
    {
      Row row{ "Gmsh", "gmsh" };
      std::fprintf(stderr, "odt_table1: Gmsh\n");
      char tmpl[] = "/tmp/odt_table1_gmsh_XXXXXX";
      const char* dir = mkdtemp(tmpl);
      if (!dir)
      {
        row.error = "cannot create a temporary directory";
      }
      else
      {
        const std::string d = dir;
        const SizedMesher run = [d](double h, odt::TetMesh& m, double& s, std::string& e) {
          return GmshCube(d, h, m, s, e);
        };
        // Spacing of N points in a volume of 8, Gmsh's sizes run a bit larger.
        const Tuned tuned = TuneVertexCount(run, 1.2 * std::cbrt(8.0 / target), -3.0, target, "Gmsh", 12);
        row.ok = tuned.ok;
        row.error = tuned.error;
        row.mesh = tuned.mesh;
        row.seconds = tuned.seconds;
        char note[256];
        std::snprintf(note, sizeof(note),
          "Gmsh: OpenCASCADE Box, `gmsh -3 -format msh2`, tuned Mesh.CharacteristicLengthMin = Max = %.4e (%d "
          "runs); time of the whole gmsh process.",
          tuned.parameter, tuned.runs);
        gmshNote = note;
        std::error_code ec;
        std::filesystem::remove_all(d, ec);
      }
      rows.push_back(std::move(row));
      finish(rows.back(), target);
    }

    for (Row& row : rows)
    {
      if (!row.ok)
      {
        continue;
      }
      const odt::fem::PoissonResult fem = odt::fem::SolvePoisson(row.mesh, odt::fem::PaperProblem());
      if (!fem.ok || !std::isfinite(fem.l2Error) || !std::isfinite(fem.h1Error))
      {
        row.ok = false;
        row.error = "FEM: " + (fem.ok ? std::string("non-finite error") : fem.error);
        ++failures;
        continue;
      }
      row.l2 = fem.l2Error;
      row.h1 = fem.h1Error;
    }

    std::printf("| method | vertices | tets | avg radius ratio | min dihedral | max dihedral | slivers < 10° | "
                "< 20° | time (s) | L2 error | H1 error |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows)
    {
      if (r.quality.tets == 0)
      {
        std::printf("| %s | – | – | – | – | – | – | – | – | – | –%s |\n", r.method.c_str(), status(r).c_str());
        continue;
      }
      std::printf("| %s | %d | %d | %.3f | %.2f° | %.2f° | %d | %d | %s | %s | %s%s |\n", r.method.c_str(),
        r.quality.vertices, r.quality.tets, r.quality.meanRadiusRatio, r.quality.minDihedral, r.quality.maxDihedral,
        r.quality.slivers10, r.quality.slivers20, Fixed(r.seconds, 3).c_str(), Sci(r.l2).c_str(),
        Sci(r.h1).c_str(), status(r).c_str());
    }
    const int n = StructuredResolution(target);
    std::printf("\n- Structured: odt::fem::CentredStructuredCube(%d): the %d³ grid on [−1,1]³ plus the centre of "
                "each of its %d³ cells, every cell split into 12 tetrahedra (the centre joined to the two "
                "triangles of each face, faces cut along the diagonal through their lowest corner); %d = %d³ + "
                "%d³ vertices. Time: building it.\n",
      n, n + 1, n, (n + 1) * (n + 1) * (n + 1) + n * n * n, n + 1, n);
    for (const std::string& note : tetgenNotes)
    {
      std::printf("- %s. Input: the bare cube PLC (8 corners, 6 square facets). Time: the final run alone.\n",
        note.c_str());
    }
    std::printf("- TetGen -O: -O10/7 is not valid for TetGen 1.5 (its parser reads one digit of level, so it "
                "means -O1 followed by the unknown switches 0, / and 7); -O9/7 is the highest level, with the full "
                "scheme (flips, smoothing, vertex insertion/deletion). TetGen's optimisation only works on "
                "tetrahedra with a dihedral angle above its bound (165° under -q), and -q already runs it at the "
                "default -O2/7 (which removes them all, hence max dihedral < 165°), so the higher level has "
                "nothing left to do: identical rows are expected, not a bug.\n");
    std::printf("- ODT rows: odt::GenerateMesh on %s (%d boundary vertices) with %d interior points, seed 0, %d "
                "global rounds of 20 L-BFGS iterations, sliver perturbation (when used) with its default 60 "
                "rounds, the quality improvement (odtImproveMesh.h) only where the row says so, with its default "
                "targets [30°, 135°]; the mesh is mapped back to user coordinates before the FEM. Time: "
                "GenerateMesh (sampling, optimisation, sliver perturbation, improvement).\n",
      domain.path.c_str(), nb, target - nb, rounds);
    if (remeshed.error.empty())
    {
      std::printf("- Rows \"boundary remeshed\" (vtkODTMesher's default mode): the same boundary remeshed first "
                  "(odt::RemeshSurface, %zu vertices matched to the %zu interior points), in %.2f s, counted in "
                  "their time.\n",
        remeshed.boundary.points.size(), target - remeshed.boundary.points.size(), remeshSeconds);
    }
    std::printf("- %s\n", gmsh ? gmshNote.c_str() : "Gmsh: not installed, row skipped.");
    std::printf("- Errors: P1 solution of −Δu = 0, u = xyz on the boundary (odt::fem::SolvePoisson, CG + IC, "
                "rtol 1e-12), ‖u − u_h‖_L2 and |u − u_h|_H1 by the 14-point degree-5 rule.\n");
    PrintCountCheck(missedCounts);
    missedCounts.clear();

    std::printf("### Reference: paper (2012 laptop), 9009 vertices, not recomputed\n\n");
    std::printf("The paper's Table 1 as published (2.66 GHz Intel laptop, 4 GB). GHS3D and NetGen are not run "
                "here; the paper gives no tet or sliver counts.\n\n");
    std::printf("| method (paper) | avg radius ratio | min dihedral | max dihedral | time (s) | L2 error | H1 "
                "error |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
    std::printf("| Structured | 0.596 | 30.00° | 135.00° | 0.017 | 2.729e-3 | 2.011e-1 |\n");
    std::printf("| TetGen | 0.781 | 7.82° | 164.99° | 0.572 | 2.159e-3 | 1.499e-1 |\n");
    std::printf("| Gmsh | 0.808 | 16.49° | 150.29° | 2.011 | 1.953e-3 | 1.468e-1 |\n");
    std::printf("| GHS3D | 0.845 | 22.88° | 136.71° | 0.483 | 1.919e-3 | 1.298e-1 |\n");
    std::printf("| NetGen | 0.872 | 25.98° | 138.02° | 11.026 | 1.805e-3 | 1.318e-1 |\n");
    std::printf("| Ours | 0.904 | 15.13° | 152.31° | 92.127 | 1.601e-3 | 1.271e-1 |\n\n");
    std::fflush(stdout);
  }

  // ------------------------------------------------------------ graded table
  if (gradedTable)
  {
    // The coarse cube: the fine one's 2402 evenly spaced boundary vertices
    // would impose a uniform size on the surface, against the density.
    const Domain domain = LoadDomain(data + "/cube_coarse.vtp");
    if (!domain.error.empty())
    {
      std::fprintf(stderr, "odt_table1: %s\n", domain.error.c_str());
      return 1;
    }
    const std::string densityPath = data + "/cube_fig8_density.vti";
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(densityPath.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    if (!image || image->GetPointData()->SetActiveScalars("Density") < 0)
    {
      std::fprintf(stderr, "odt_table1: no Density array in %s\n", densityPath.c_str());
      return 1;
    }
    const std::unique_ptr<odt::DensityField> grid = odt::bench::MakeGridDensity(image, domain.norm);
    const odt::DensityField& density = *grid;
    const int requested =
      static_cast<int>(std::lround(static_cast<double>(PaperGradedVertices) * vertices / PaperVertices));
    const int target = std::max(requested, MinimumTotal(domain));
    const int nb = static_cast<int>(domain.boundary.points.size());
    std::printf("## Graded: the paper's Figure 8 density on the cube, %d vertices\n\n", target);
    if (target != requested)
    {
      std::printf("(raised from %d: %s has %d boundary vertices and needs at least half as many inside)\n\n",
        requested, domain.path.c_str(), nb);
    }
    std::vector<Row> rows;
    const OdtRowSpec odtRows[] = { { "ODT L-BFGS", "graded_odt_lbfgs", odt::Optimizer::LBFGS, 0.0 },
      { "ODT global", "graded_odt_global", odt::Optimizer::GlobalODT, 0.0 },
      { "ODT global + sliver 15°", "graded_odt_global_sliver15", odt::Optimizer::GlobalODT, 15.0 },
      { "ODT global + sliver 15° + improvement", "graded_odt_global_sliver15_improved", odt::Optimizer::GlobalODT,
        15.0, true },
      { "ODT global + sliver 15°, boundary remeshed, h ≤ 0.5", "graded_odt_global_sliver15_remeshed",
        odt::Optimizer::GlobalODT, 15.0, false, true },
      { "ODT global + sliver 15° + improvement, boundary remeshed, h ≤ 0.5", "graded_odt_global_sliver15_improved_remeshed",
        odt::Optimizer::GlobalODT, 15.0, true, true } };
    // The remeshed row caps the size at h ≤ 0.5 (MaximumEdgeLength, issue
    // 12's setting): on the cube's faces the Figure 8 density is at its
    // floor, where ρ^(4/5) alone gives the whole boundary 49 vertices.
    constexpr double GradedCap = 0.5;
    odt::MesherParameters capSizes;
    capSizes.numberOfInteriorPoints = target - nb;
    capSizes.maximumEdgeLength = GradedCap / domain.norm.scale;
    const odt::SizePlan capPlan =
      odt::PlanSizes(odt::SampleDomain(domain.boundary), domain.boundary, density, capSizes, nb);
    const odt::FlooredDensity capped(density, capPlan.densityFloor);
    std::fprintf(stderr, "odt_table1: graded: remeshing the boundary\n");
    double remeshSeconds = 0.0;
    const Domain remeshed = RemeshedDomain(domain, capped, target, remeshSeconds);
    for (const OdtRowSpec& o : odtRows)
    {
      std::fprintf(stderr, "odt_table1: graded %s\n", o.method);
      const odt::DensityField& rowDensity =
        o.remeshed ? static_cast<const odt::DensityField&>(capped) : static_cast<const odt::DensityField&>(density);
      rows.push_back(RunOdtRow(o, domain, remeshed, remeshSeconds, rowDensity, rounds, target));
      finish(rows.back(), target);
    }
    std::string tetgenNote;
    {
      Row row{ "TetGen -pq1.414aV (uniform)", "graded_tetgen" };
      std::fprintf(stderr, "odt_table1: graded TetGen\n");
      const SizedMesher run = [](double v, odt::TetMesh& m, double& s, std::string& e) {
        char switches[128];
        std::snprintf(switches, sizeof(switches), "pq1.414a%.6eQ", v);
        return TetGenCube(switches, m, s, e);
      };
      const Tuned tuned = TuneVertexCount(run, 4.0 / target, -1.0, target, "graded TetGen");
      row.ok = tuned.ok;
      row.error = tuned.error;
      row.mesh = tuned.mesh;
      row.seconds = tuned.seconds;
      char note[256];
      std::snprintf(note, sizeof(note), "TetGen -pq1.414aV (uniform): tuned V = %.4e (%d TetGen runs)",
        tuned.parameter, tuned.runs);
      tetgenNote = note;
      std::fprintf(stderr, "  %s\n", note);
      rows.push_back(std::move(row));
      finish(rows.back(), target);
    }
    for (Row& row : rows)
    {
      if (!row.ok)
      {
        continue;
      }
      DensityFit(row.mesh, density, domain.norm, row.cv, row.slope);
      if (!std::isfinite(row.cv) || !std::isfinite(row.slope))
      {
        row.ok = false;
        row.error = "non-finite density-fit figures";
        ++failures;
      }
    }
    std::printf("| method | vertices | tets | avg radius ratio | min dihedral | max dihedral | slivers < 10° | "
                "< 20° | time (s) | CV of \\|τ\\|·ρ^(3/5) | slope log h / log ρ |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Row& r : rows)
    {
      if (r.quality.tets == 0)
      {
        std::printf("| %s | – | – | – | – | – | – | – | – | – | –%s |\n", r.method.c_str(), status(r).c_str());
        continue;
      }
      std::printf("| %s | %d | %d | %.3f | %.2f° | %.2f° | %d | %d | %s | %s | %s%s |\n", r.method.c_str(),
        r.quality.vertices, r.quality.tets, r.quality.meanRadiusRatio, r.quality.minDihedral, r.quality.maxDihedral,
        r.quality.slivers10, r.quality.slivers20, Fixed(r.seconds, 3).c_str(), Fixed(r.cv, 3).c_str(),
        Fixed(r.slope, 3).c_str(), status(r).c_str());
    }
    std::printf("\n- Density: %s (array Density: exp(−20|x|²) + 0.05 sin²(πx) sin²(πy) sin²(πz)), cubic B-spline "
                "interpolation floored at 1e-6 of the maximum, the mesher's own density adaptor, also used for ρ at "
                "the centroids below.\n",
      densityPath.c_str());
    std::printf("- ODT rows: %s (%d boundary vertices) with %d interior points, seed 0, %d global rounds.\n",
      domain.path.c_str(), nb, target - nb, rounds);
    if (remeshed.error.empty())
    {
      std::printf("- Row \"boundary remeshed, h ≤ %.1f\": the density capped at the edge length %.1f "
                  "(MaximumEdgeLength: raised to at least %.3g), the boundary remeshed first with ρ_s = ρ^(4/5) of "
                  "it (%zu vertices, %zu interior points), in %.2f s, counted in its time; the CV and the slope are "
                  "against the uncapped density.\n",
        GradedCap, GradedCap, capPlan.densityFloor, remeshed.boundary.points.size(),
        target - remeshed.boundary.points.size(), remeshSeconds);
    }
    std::printf("- %s, on the bare cube PLC: the ungraded contrast.\n", tetgenNote.c_str());
    std::printf("- CV: std/mean over the tets of |τ|·ρ(centroid)^(3/5), which the ODT optimum equidistributes "
                "(lower is better). Slope: least-squares slope of log(mean edge length of the tet) against "
                "log ρ(centroid); theory −1/5 = −0.200, an ungraded mesh ≈ 0.\n");
    PrintCountCheck(missedCounts);
  }

  std::printf("Total run time: %.1f s%s%s\n", Seconds(runStart), meshDir.empty() ? "" : "; meshes in ",
    meshDir.c_str());
  if (failures > 0)
  {
    std::printf("\n**%d row(s) failed** (see above)\n", failures);
    return 1;
  }
  return 0;
}
