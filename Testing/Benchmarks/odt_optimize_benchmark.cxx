// SPDX-License-Identifier: BSD-3-Clause
// The mesh optimiser (issue 16's figures): meshes of other generators and of
// the project's own mesher, before and after odt::OptimizeMesh.
//
//   odt_optimize_benchmark [--vertices N] [--rounds M] [--shapes cube,lshape,torus,hand]
//                          [--sources tetgen,gmsh,odt] [--lbfgs]
//
// For each shape (Data/cube.vtp, Data/lshape.vtp, Data/torus.vtp,
// ../shared/data/hand.vtp or femur.vtp) and each source:
//  - tetgen: TetGen 1.5 -pq1.414aV (its quality mesher, through the core's
//    guarded call), V chosen for about N vertices;
//  - gmsh: Debian's `gmsh` binary (skipped when not installed) on the
//    surface as STL (Merge, Surface Loop, Volume; -3, msh2), element size for
//    about N vertices;
//  - odt: this project's mesher (odt::MeshSurface: global ODT + sliver
//    perturbation, no improvement), N - boundary interior points;
// one row before and one after: average radius ratio, dihedral range, tets
// below 10° and 20°, the P1 Poisson errors (cube only: u = xyz, the paper's
// Table 1 problem, odt::fem::SolvePoisson), the optimiser's time, and as the
// peer in the same run one TetGen CDT of the same points (-pYQ). Timings on
// a shared machine are noisy: compare the ratio column.
#include "odtBenchmarkUtilities.h"
#include "odtGeometry.h"
#include "odtMeshFiles.h"
#include "odtOptimizeMesh.h"
#include "odtPipeline.h"
#include "odtPoisson.h"
#include "odtQuality.h"
#include "odtTetGenCall.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Shape
{
  std::string name;
  std::string path;
  bool poisson; ///< the cube (-1,1)^3 of the paper's Poisson problem
};

struct Row
{
  std::string shape, source;
  odt::TetMesh mesh; ///< input's coordinates
  double seconds = 0.0; ///< the generator's time
  std::string note;
};

std::vector<std::string> Split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
  {
    out.push_back(item);
  }
  return out;
}

double Volume(const odt::TetMesh& m)
{
  double v = 0.0;
  for (const odt::Tetrahedron& t : m.tets)
  {
    v += odt::SignedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
  }
  return v;
}

/// TetGen -pq1.414aV with V for about N vertices: a first run at V =
/// volume / (5.5 N) (about 5.5 tets per vertex in TetGen's quality meshes),
/// then one correction (the vertex count goes as 1/V away from the boundary).
bool TetGenInput(const odt::SurfaceMesh& surface, double volume, int vertices, Row& row)
{
  constexpr double TetsPerVertex = 5.5;
  double v = volume / (TetsPerVertex * vertices);
  char switches[64];
  std::string error;
  for (int run = 0; run < 2 && error.empty(); ++run)
  {
    if (run == 1)
    {
      const double interior = static_cast<double>(row.mesh.points.size() - surface.points.size());
      const double wanted = static_cast<double>(vertices) - static_cast<double>(surface.points.size());
      v *= wanted > 0.0 && interior > 0.0 ? interior / wanted : 1.0;
    }
    std::snprintf(switches, sizeof(switches), "pq1.414a%.6eQ", v);
    const auto start = Clock::now();
    error = odt::detail::TetGenMesh(switches, surface, row.mesh);
    row.seconds = Seconds(start);
  }
  row.note = std::string("`") + switches + "` (time of the second, tuned run)";
  if (!error.empty())
  {
    std::fprintf(stderr, "TetGen failed: %s\n", error.c_str());
  }
  return error.empty();
}

bool GmshInput(const odt::SurfaceMesh& surface, double volume, int vertices, Row& row)
{
  if (std::system("command -v gmsh >/dev/null 2>&1") != 0)
  {
    row.note = "gmsh not installed";
    return false;
  }
  const std::string dir = std::filesystem::temp_directory_path() / "odt_optimize_benchmark";
  std::filesystem::create_directories(dir);
  {
    std::ofstream stl(dir + "/surface.stl");
    stl.precision(17);
    stl << "solid s\n";
    for (const odt::Triangle& t : surface.triangles)
    {
      const odt::Vec3 n = (surface.points[t[1]] - surface.points[t[0]])
                            .cross(surface.points[t[2]] - surface.points[t[0]])
                            .normalized();
      stl << "facet normal " << n[0] << " " << n[1] << " " << n[2] << "\nouter loop\n";
      for (int v : t)
      {
        stl << "vertex " << surface.points[v][0] << " " << surface.points[v][1] << " " << surface.points[v][2]
            << "\n";
      }
      stl << "endloop\nendfacet\n";
    }
    stl << "endsolid s\n";
  }
  // The spacing of N vertices in the volume; Gmsh's sizes come out a little
  // finer than asked (measured: about 1.2x the vertices), hence the factor.
  const double h = 1.1 * std::cbrt(volume / vertices);
  {
    std::ofstream geo(dir + "/volume.geo");
    geo << "Merge \"surface.stl\";\nSurface Loop(1) = {1};\nVolume(1) = {1};\n"
        << "Mesh.CharacteristicLengthMax = " << h << ";\nMesh.CharacteristicLengthMin = " << h << ";\n";
  }
  const std::string command = "cd \"" + dir + "\" && gmsh volume.geo -3 -format msh2 -o volume.msh > gmsh.log 2>&1";
  const auto start = Clock::now();
  const int status = std::system(command.c_str());
  row.seconds = Seconds(start);
  odt::MeshFile file;
  const std::string error = status == 0 ? odt::ReadGmsh(dir + "/volume.msh", file) : "gmsh failed";
  if (!error.empty() || file.tets.empty())
  {
    std::fprintf(stderr, "Gmsh: %s (see %s/gmsh.log)\n", error.c_str(), dir.c_str());
    return false;
  }
  row.mesh = odt::TetMesh{ file.points, file.tets, 0 };
  char note[96];
  std::snprintf(note, sizeof(note), "`gmsh -3`, size %.4g (process time)", h);
  row.note = note;
  return true;
}

bool OdtInput(const odt::SurfaceMesh& surface, int vertices, int rounds, Row& row)
{
  const odt::Normalisation n = odt::Normalisation::FromPoints(surface.points);
  odt::SurfaceMesh unit = surface;
  for (odt::Vec3& p : unit.points)
  {
    p = n.ToUnit(p);
  }
  odt::MesherParameters p;
  p.numberOfInteriorPoints = std::max(0, vertices - static_cast<int>(surface.points.size()));
  p.globalRounds = rounds;
  const auto start = Clock::now();
  const odt::PipelineResult r = odt::MeshSurface(unit, odt::UniformDensity(), nullptr, p);
  row.seconds = Seconds(start);
  if (!r.error.empty())
  {
    std::fprintf(stderr, "ODT mesher: %s\n", r.error.c_str());
    return false;
  }
  row.mesh = r.mesher.mesh;
  for (odt::Vec3& q : row.mesh.points)
  {
    q = n.FromUnit(q);
  }
  char note[96];
  std::snprintf(note, sizeof(note), "global ODT (%d rounds) + sliver, no improvement", rounds);
  row.note = note;
  return true;
}

/// One TetGen CDT of the optimiser's points with its constraints: the peer
/// cost measured in the same run.
double PeerSeconds(const odt::MeshOptimizerResult& r)
{
  std::vector<odt::Vec3> points = r.constraints.points;
  const odt::TetMesh& m = r.mesher.mesh;
  points.insert(points.end(), m.points.begin() + m.numberOfBoundaryPoints, m.points.end());
  const auto start = Clock::now();
  odt::detail::TetGenConstrainedDelaunay(
    points, r.constraints.triangles, static_cast<int>(r.constraints.points.size()), nullptr);
  return Seconds(start);
}

void PrintRow(const char* stage, const Row& row, const odt::TetMesh& mesh, bool poisson, double seconds,
  const std::string& ratio)
{
  const odt::QualitySummary q = odt::SummarizeQuality(mesh);
  std::string errors = "| – | – ";
  if (poisson)
  {
    const odt::fem::PoissonResult fem = odt::fem::SolvePoisson(mesh, odt::fem::PaperProblem());
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "| %.4e | %.4e ", fem.l2Error, fem.h1Error);
    errors = buffer;
  }
  std::printf("| %s | %s | %s | %d | %d | %.4f | %.2f°–%.2f° | %d | %d %s| %.2f | %s |\n", row.shape.c_str(),
    row.source.c_str(), stage, q.vertices, q.tets, q.meanRadiusRatio, q.minDihedral, q.maxDihedral, q.slivers10,
    q.slivers20, errors.c_str(), seconds, ratio.c_str());
  std::fflush(stdout);
}

void Optimise(const Row& row, bool poisson, const odt::MeshOptimizerParameters& parameters)
{
  PrintRow("before", row, row.mesh, poisson, row.seconds, "");
  odt::MeshOptimizerInput input;
  const odt::Normalisation n = odt::Normalisation::FromPoints(row.mesh.points);
  for (const odt::Vec3& p : row.mesh.points)
  {
    input.points.push_back(n.ToUnit(p));
  }
  input.tets = row.mesh.tets;
  const auto start = Clock::now();
  const odt::MeshOptimizerResult r = odt::OptimizeMesh(input, odt::UniformDensity(), parameters);
  const double seconds = Seconds(start);
  if (!r.error.empty())
  {
    std::printf("| %s | %s | after | failed: %s |\n", row.shape.c_str(), row.source.c_str(), r.error.c_str());
    return;
  }
  odt::TetMesh out = r.mesher.mesh;
  for (std::size_t i = 0; i < out.points.size(); ++i)
  {
    out.points[i] = r.source[i] >= 0 ? row.mesh.points[r.source[i]] : n.FromUnit(out.points[i]);
  }
  const double peer = PeerSeconds(r);
  char ratio[64];
  std::snprintf(ratio, sizeof(ratio), "%.0f CDTs (%.3f s each)", seconds / peer, peer);
  PrintRow("after", row, out, poisson, seconds, ratio);
  const double v0 = Volume(row.mesh), v1 = Volume(out);
  if (std::abs(v1 - v0) > 1e-9 * std::abs(v0))
  {
    std::printf("  volume changed: %.15g -> %.15g\n", v0, v1);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  int vertices = 9000, rounds = 20;
  bool lbfgs = false;
  std::vector<std::string> shapes = { "cube", "lshape", "torus", "hand" }, sources = { "tetgen", "gmsh", "odt" };
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto value = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--vertices")
      vertices = std::stoi(value());
    else if (a == "--rounds")
      rounds = std::stoi(value());
    else if (a == "--shapes")
      shapes = Split(value());
    else if (a == "--sources")
      sources = Split(value());
    else if (a == "--lbfgs")
      lbfgs = true;
    else
    {
      std::fprintf(stderr, "usage: %s [--vertices N] [--rounds M] [--shapes LIST] [--sources LIST] [--lbfgs]\n",
        argv[0]);
      return 2;
    }
  }
  const std::string data = ODT_DATA_DIR;
  // ../shared/data next to the repository (a worktree one level deeper).
  std::string shared = data + "/../../shared/data";
  if (!std::filesystem::exists(shared))
  {
    shared = data + "/../../../shared/data";
  }
  const std::vector<Shape> known = { { "cube", data + "/cube.vtp", true }, { "lshape", data + "/lshape.vtp", false },
    { "torus", data + "/torus.vtp", false }, { "hand", shared + "/hand.vtp", false },
    { "femur", shared + "/femur.vtp", false } };
  odt::MeshOptimizerParameters parameters;
  parameters.stages.globalRounds = rounds;
  if (lbfgs)
  {
    parameters.stages.optimizer = odt::Optimizer::LBFGS;
  }
  std::printf("Mesh optimiser: %s%s, sliver perturbation, improvement [30°, 135°]; about %d vertices per "
              "input.\n\n",
    lbfgs ? "L-BFGS" : "global ODT, rounds ", lbfgs ? "" : std::to_string(rounds).c_str(), vertices);
  std::printf("| shape | input | | vertices | tets | avg radius ratio | dihedral | < 10° | < 20° | L2 | H1 | time "
              "(s) | optimiser / one TetGen CDT |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> notes;
  for (const std::string& name : shapes)
  {
    const auto shape = std::find_if(known.begin(), known.end(), [&](const Shape& s) { return s.name == name; });
    if (shape == known.end() || !std::filesystem::exists(shape->path))
    {
      std::fprintf(stderr, "no shape '%s'\n", name.c_str());
      continue;
    }
    const odt::SurfaceMesh surface = odt::bench::ReadSurface(shape->path);
    odt::TetMesh cdt;
    odt::detail::TetGenMesh("pQ", surface, cdt);
    const double volume = Volume(cdt);
    for (const std::string& source : sources)
    {
      Row row;
      row.shape = name;
      row.source = source;
      const bool ok = source == "tetgen" ? TetGenInput(surface, volume, vertices, row)
        : source == "gmsh"               ? GmshInput(surface, volume, vertices, row)
        : source == "odt"                ? OdtInput(surface, vertices, rounds, row)
                                         : false;
      notes.push_back(name + " / " + source + ": " + row.note);
      if (ok)
      {
        Optimise(row, shape->poisson, parameters);
      }
    }
  }
  std::printf("\n");
  for (const std::string& n : notes)
  {
    std::printf("- %s\n", n.c_str());
  }
  std::printf("- time: the generator's (before rows) and the optimiser's (after rows), one thread, a shared "
              "2-core machine; the last column is the optimiser's time in TetGen CDTs of its output's points "
              "measured in the same run.\n- L2/H1: P1 solution of the paper's Poisson problem (u = xyz), "
              "odt::fem::SolvePoisson.\n- peak memory %.0f MB.\n",
    odt::bench::PeakMemoryMB());
  return 0;
}
