// SPDX-License-Identifier: BSD-3-Clause
// The mesh-improvement stage (odtImproveMesh.h) on whole meshes:
//  - a Delaunay mesh of random points in a cube (thousands of slivers, the
//    hardest input) and an ODT mesh of the same cube through the driver: the
//    output is valid (positive tets, the boundary faces are the input
//    triangles, the volume is exact, the boundary vertices first and
//    unmoved), the worst quality never decreases from pass to pass, the
//    dihedral range gets into the target (or close), the density array
//    follows the new numbering, the Delaunay flag is honest;
//  - the same input gives the same output (deterministic);
//  - an abort leaves a valid, partly improved mesh;
//  - boundary sliding on a cube: every boundary vertex stays on its face
//    plane (and feature-edge vertices on their edge), corners do not move,
//    the boundary still covers the cube's surface exactly;
//  - the locked-sliver insertion on a sphere meshed from its boundary alone:
//    far fewer locked slivers, a valid mesh, the same output twice;
//  - bad parameters and a broken mesh are refused with a reason.
#include "odtEnergy.h"
#include "odtImproveMesh.h"
#include "odtMesher.h"
#include "odtQuality.h"
#include "odtRandom.h"
#include "odtTestShapes.h"
#include "odtTriangulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

using namespace odt;
using odt::test::Check;

namespace
{

/// Reduced (the sanitizer tier): half the random and interior points.
int Points(int n)
{
  return test::Reduced() ? n / 2 : n;
}

/// A Delaunay mesh (TetGen's CDT) of the cube's boundary and random points
/// kept a little away from it.
TetMesh RandomDelaunay(const SurfaceMesh& boundary, int points, std::uint64_t seed, double margin)
{
  Random random(seed);
  std::vector<Vec3> all = boundary.points;
  for (int i = 0; i < points; ++i)
  {
    all.emplace_back(random.Uniform(-0.5 + margin, 0.5 - margin), random.Uniform(-0.5 + margin, 0.5 - margin),
      random.Uniform(-0.5 + margin, 0.5 - margin));
  }
  TetGenTriangulator tetgen(boundary.triangles, static_cast<int>(boundary.points.size()));
  const TriangulationResult r = tetgen.Triangulate(all);
  TetMesh mesh;
  if (r.status == TriangulationStatus::Ok && r.steinerPoints.empty())
  {
    mesh.points = all;
    mesh.tets = r.tets;
    mesh.numberOfBoundaryPoints = static_cast<int>(boundary.points.size());
  }
  return mesh;
}

/// Worst quality non-decreasing within each objective (the relaxation is
/// measured in the biased one, as the second objective).
bool WorstNeverDecreases(const ImproveOutcome& o)
{
  const auto measure = [](int objective) { return objective == 0 ? 0 : 1; };
  for (size_t i = 1; i < o.history.size(); ++i)
  {
    const ImprovePassRecord &a = o.history[i - 1], &b = o.history[i];
    if (measure(a.objective) == measure(b.objective) && b.worstQuality < a.worstQuality)
    {
      std::printf("  pass %d: worst %.6f after %.6f\n", b.pass, b.worstQuality, a.worstQuality);
      return false;
    }
  }
  return true;
}

void PrintHistory(const ImproveOutcome& o)
{
  for (const ImprovePassRecord& r : o.history)
  {
    std::printf("  pass %d (%s): worst %.4f, dihedral %.2f-%.2f, %d outside, %d operations\n", r.pass,
      r.objective == 0 ? "min sine" : r.objective == 1 ? "biased" : "ODT relaxation", r.worstQuality,
      r.minDihedral, r.maxDihedral, r.outside, r.operations);
  }
}

void CheckValid(const char* what, const TetMesh& mesh, const SurfaceMesh& boundary, double volume)
{
  const test::MeshValidity v = test::CheckMesh(mesh, boundary);
  std::printf("  %s: %zu points, %zu tets, volume %.15f (expected %.15f)\n", what, mesh.points.size(),
    mesh.tets.size(), v.totalVolume, volume);
  Check(v.nonPositiveTets == 0, (std::string(what) + ": every tet has positive volume").c_str());
  Check(v.boundaryMatches, (std::string(what) + ": the boundary faces are exactly the input triangles").c_str());
  Check(std::abs(v.totalVolume - volume) <= 1e-12 * volume,
    (std::string(what) + ": the volume is kept (rel. 1e-12)").c_str());
  Check(v.missingInputVertices == 0, (std::string(what) + ": the input vertices are first and unmoved").c_str());
}

void TestRandomDelaunay()
{
  std::printf("--- a Delaunay mesh of random points\n");
  const SurfaceMesh cube = test::GridCube(4, -0.5, 0.5);
  const TetMesh input = RandomDelaunay(cube, Points(400), 5, 0.02);
  Check(!input.tets.empty(), "TetGen meshes the random points");
  Check(IsConstrainedDelaunay(input), "TetGen's output is (constrained) Delaunay");
  const QualitySummary before = SummarizeQuality(input);
  UniformDensity uniform;
  TetMesh mesh = input;
  std::vector<double> density(mesh.points.size(), 1.0);
  ImproveParameters p;
  const ImproveOutcome o = ImproveMesh(mesh, density, uniform, p);
  PrintHistory(o);
  const QualitySummary after = SummarizeQuality(mesh);
  std::printf("  dihedral %.2f-%.2f -> %.2f-%.2f, outside [30, 135]: %d -> %d, mean radius ratio %.3f -> %.3f\n",
    before.minDihedral, before.maxDihedral, after.minDihedral, after.maxDihedral, o.outsideBefore, o.outsideAfter,
    before.meanRadiusRatio, after.meanRadiusRatio);
  std::printf("  kept: %d edge removals, %d face removals, %d smoothings, %d contractions, %d insertions\n",
    o.edgeRemovals, o.faceRemovals, o.smoothings, o.contractions, o.insertions);
  Check(o.error.empty(), "no error");
  CheckValid("random Delaunay", mesh, cube, 1.0);
  Check(WorstNeverDecreases(o), "the worst quality never decreases from pass to pass");
  Check(o.history.back().worstQuality >= o.history.front().worstQuality,
    "the last pass is at least as good as the first");
  Check(after.minDihedral > before.minDihedral + 15.0 && after.maxDihedral < before.maxDihedral - 20.0,
    "both ends of the dihedral range move in by more than 15° / 20°");
  Check(o.outsideAfter < o.outsideBefore / 4, "fewer than a quarter of the tets outside the target are left");
  Check(o.edgeRemovals > 0 && o.faceRemovals > 0 && o.smoothings > 0,
    "flips, multi-face removals and smoothing all contribute");
  Check(density.size() == mesh.points.size(), "the density array follows the new numbering");
  const ImprovePassRecord& relaxation = o.history.back();
  const ImprovePassRecord& last = o.history[o.history.size() - 2];
  std::printf("  ODT relaxation: %d vertices moved, %d -> %d outside\n", o.relaxationMoves, last.outside,
    relaxation.outside);
  Check(relaxation.objective == 2 && o.relaxationMoves > 0 && relaxation.outside <= last.outside &&
      relaxation.worstQuality >= last.worstQuality,
    "the ODT relaxation moves vertices without a new tet outside the target or a lower worst quality");
  Check(!IsConstrainedDelaunay(mesh), "the improved mesh is reported as not Delaunay");

  std::printf("--- a mean radius ratio floor stops the run\n");
  // The stage sets the floor to the mean before less 0.01 (a run below it
  // is undone); here one above any mesh's mean: the first pass ends it.
  ImproveParameters floored = p;
  floored.meanRadiusRatioFloor = 0.99;
  TetMesh stopped = input;
  std::vector<double> density4(stopped.points.size(), 1.0);
  const ImproveOutcome f = ImproveMesh(stopped, density4, uniform, floored);
  std::printf("  %d pass(es), mean radius ratio %.4f after it\n", f.passes, f.history.back().meanRadiusRatio);
  Check(f.error.empty() && f.belowMeanFloor && f.passes == 1 && f.history.size() == 1,
    "a pass that leaves the mean radius ratio below the floor is the last");
  Check(!o.belowMeanFloor && o.history.front().meanRadiusRatio > 0.0, "without a floor the run goes on");
  floored.meanRadiusRatioFloor = 1.5;
  Check(!floored.check().empty(), "a floor outside [0, 1] is refused");

  std::printf("--- determinism\n");
  TetMesh again = input;
  std::vector<double> density2(again.points.size(), 1.0);
  ImproveMesh(again, density2, uniform, p);
  Check(again.points == mesh.points && again.tets == mesh.tets, "the same input gives the same mesh, bit for bit");

  std::printf("--- abort\n");
  struct AbortAfter : Visitor
  {
    int polls = 0;
    bool ShouldAbort() override { return ++this->polls > 2; }
  } abort;
  TetMesh partial = input;
  std::vector<double> density3(partial.points.size(), 1.0);
  const ImproveOutcome a = ImproveMesh(partial, density3, uniform, p, &abort);
  std::printf("  aborted after %d polls: %d operations kept\n", abort.polls, a.Operations());
  Check(a.reason == StopReason::Aborted, "an abort stops the stage with StopReason::Aborted");
  CheckValid("aborted", partial, cube, 1.0);

  std::printf("--- refusals\n");
  ImproveParameters bad;
  bad.minimumDihedralTarget = 75.0;
  TetMesh untouched = input;
  const ImproveOutcome refused = ImproveMesh(untouched, density, uniform, bad);
  Check(!refused.error.empty() && refused.reason == StopReason::Failed && untouched.tets == input.tets,
    ("a minimum target above 70° is refused, the mesh untouched (" + refused.error + ")").c_str());
  TetMesh broken = input;
  broken.tets.push_back(broken.tets.front());
  const ImproveOutcome invalid = ImproveMesh(broken, density, uniform, p);
  Check(!invalid.error.empty(), ("a mesh with a repeated tet is refused (" + invalid.error + ")").c_str());
}

/// Tetrahedra with four boundary vertices and a dihedral angle below `degrees`.
int LockedBelow(const TetMesh& mesh, double degrees)
{
  int locked = 0;
  for (const Tetrahedron& t : mesh.tets)
  {
    const TetQuality q = ComputeTetQuality(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    locked += q.minDihedral < degrees &&
      std::all_of(t.begin(), t.end(), [&](int v) { return v < mesh.numberOfBoundaryPoints; });
  }
  return locked;
}

/**
 * The locked-sliver insertion: the boundary of a coarse sphere meshed with no
 * interior point (every tet is locked: its four vertices are on the
 * boundary, so no smoothing can move them, and hundreds are slivers). The
 * improvement at the sliver bound with the insertion must leave far fewer
 * locked slivers than without it, a valid mesh, and a worst quality no lower.
 */
void TestLockedSlivers()
{
  std::printf("--- locked slivers (a sphere's boundary, no interior point)\n");
  const SurfaceMesh sphere = test::Icosphere(2, 0.5);
  const TetMesh input = RandomDelaunay(sphere, 0, 1, 0.0);
  Check(!input.tets.empty(), "TetGen meshes the sphere's boundary alone");
  UniformDensity uniform;
  ImproveParameters p = WithTargetsAtSliverBound(ImproveParameters(), 15.0);
  ImproveParameters off = p;
  off.lockedSliverAngle = 0.0;
  TetMesh without = input, with = input, again = input;
  std::vector<double> d0(input.points.size(), 1.0), d1 = d0, d2 = d0;
  ImproveMesh(without, d0, uniform, off);
  const ImproveOutcome o = ImproveMesh(with, d1, uniform, p);
  ImproveMesh(again, d2, uniform, p);
  const double volume = test::CheckMesh(input, sphere).totalVolume;
  const int lockedBefore = LockedBelow(input, 15.0), lockedWithout = LockedBelow(without, 15.0),
            lockedWith = LockedBelow(with, 15.0);
  std::printf("  %zu tets; locked tets below 15°: %d before, %d improved without the insertion, %d with it (%d "
              "slivers changed, %d insertions in all); minimum dihedral %.2f° -> %.2f°\n",
    input.tets.size(), lockedBefore, lockedWithout, lockedWith, o.lockedInsertions, o.insertions,
    SummarizeQuality(input).minDihedral, SummarizeQuality(with).minDihedral);
  CheckValid("with the locked-sliver insertion", with, sphere, volume);
  Check(o.lockedInsertions > 0 && lockedWith < lockedWithout / 4,
    "the insertion leaves fewer than a quarter of the locked slivers the other operations leave");
  Check(SummarizeQuality(with).minDihedral >= SummarizeQuality(input).minDihedral,
    "the smallest dihedral angle does not fall");
  Check(again.points == with.points && again.tets == with.tets, "the insertion is deterministic");
  ImproveParameters bad;
  bad.lockedSliverAngle = 80.0;
  Check(!bad.check().empty(), ("a locked-sliver angle above 70° is refused (" + bad.check() + ")").c_str());
}

void TestDriver()
{
  std::printf("--- through the driver: L-BFGS + sliver perturbation + improvement\n");
  const SurfaceMesh cube = test::GridCube(5, -0.5, 0.5);
  UniformDensity uniform;
  MesherParameters p;
  p.optimizer = Optimizer::LBFGS;
  p.numberOfInteriorPoints = Points(500);
  p.maxIterations = test::Reduced() ? 30 : 60;
  p.sliverPerturbation = true;
  p.randomSeed = 2;
  p.qualityImprovement = false;
  MesherResult plain;
  GenerateMesh(cube, uniform, p, plain);
  p.qualityImprovement = true;
  MesherResult improved;
  GenerateMesh(cube, uniform, p, improved);
  Check(plain.error.empty() && improved.error.empty(), "both runs succeed");
  const QualitySummary a = SummarizeQuality(plain.mesh), b = SummarizeQuality(improved.mesh);
  std::printf("  dihedral %.2f-%.2f -> %.2f-%.2f, mean radius ratio %.4f -> %.4f, energy %.6e -> %.6e\n",
    a.minDihedral, a.maxDihedral, b.minDihedral, b.maxDihedral, a.meanRadiusRatio, b.meanRadiusRatio, plain.energy,
    improved.energy);
  PrintHistory(improved.improvement);
  CheckValid("driver", improved.mesh, cube, 1.0);
  Check(plain.delaunay && !improved.delaunay, "the Delaunay flag: 1 without improvement, 0 with");
  Check(std::abs(improved.energy - MeshEnergy(improved.mesh.points, improved.mesh.tets, improved.density)) <=
      1e-12 * improved.energy,
    "the reported energy is that of the final mesh");
  Check(improved.density.size() == improved.mesh.points.size(), "one density value per output point");
  Check(b.minDihedral >= 28.0 && b.maxDihedral <= 138.0,
    "the ODT mesh (15.0°-158.8° before) ends within [28°, 138°] (measured 28.7°-137.1°)");
  Check(b.meanRadiusRatio >= a.meanRadiusRatio - 0.005, "the mean radius ratio stays within 0.005 of ODT's");
  Check(!improved.stages.empty() && std::string(improved.stages.back().name) == "mesh improvement",
    "the improvement is the last stage of the run");
}

/// Whether p is on the surface of [-0.5, 0.5]^3 (one coordinate exactly ±0.5).
int FacesOn(const Vec3& p)
{
  int n = 0;
  for (int k = 0; k < 3; ++k)
  {
    n += std::abs(p[k]) == 0.5;
  }
  return n;
}

void TestSliding()
{
  std::printf("--- boundary sliding on a cube\n");
  const SurfaceMesh cube = test::GridCube(6, -0.5, 0.5);
  const TetMesh input = RandomDelaunay(cube, Points(300), 9, 0.03);
  UniformDensity uniform;
  TetMesh mesh = input;
  std::vector<double> density(mesh.points.size(), 1.0);
  ImproveParameters p;
  p.boundaryVertexSliding = true;
  const ImproveOutcome o = ImproveMesh(mesh, density, uniform, p);
  PrintHistory(o);
  std::printf("  %d boundary vertices slid, %d free vertices smoothed\n", o.boundarySmoothings, o.smoothings);
  Check(o.boundarySmoothings > 0, "some boundary vertices slide");
  const int nb = input.numberOfBoundaryPoints;
  int moved = 0, offPlane = 0, cornersMoved = 0, leftFeature = 0;
  for (int v = 0; v < nb; ++v)
  {
    const Vec3 &a = input.points[v], &b = mesh.points[v];
    moved += a != b;
    offPlane += FacesOn(b) < 1;
    cornersMoved += FacesOn(a) == 3 && a != b;
    leftFeature += FacesOn(a) == 2 && FacesOn(b) != 2;
  }
  std::printf("  %d boundary vertices moved; off their face: %d; corners moved: %d; edge vertices off their "
              "edge: %d\n",
    moved, offPlane, cornersMoved, leftFeature);
  Check(moved > 0 && offPlane == 0, "every moved boundary vertex is still exactly on a face of the cube");
  Check(cornersMoved == 0 && leftFeature == 0, "corners stay, edge vertices stay on their edge");
  // The boundary faces still tile the cube's surface: area 6, each face in
  // one face plane of the cube.
  std::map<std::array<int, 3>, int> faces;
  for (const Tetrahedron& t : mesh.tets)
  {
    const int f[4][3] = { { t[1], t[2], t[3] }, { t[0], t[2], t[3] }, { t[0], t[1], t[3] }, { t[0], t[1], t[2] } };
    for (const auto& face : f)
    {
      std::array<int, 3> key = { face[0], face[1], face[2] };
      std::sort(key.begin(), key.end());
      ++faces[key];
    }
  }
  double area = 0.0;
  int notPlanar = 0, interiorVertexOnBoundary = 0;
  for (const auto& [key, count] : faces)
  {
    if (count != 1)
    {
      continue;
    }
    const Vec3 &a = mesh.points[key[0]], &b = mesh.points[key[1]], &c = mesh.points[key[2]];
    area += 0.5 * (b - a).cross(c - a).norm();
    bool shared = false;
    for (int k = 0; k < 3; ++k)
    {
      shared = shared || (std::abs(a[k]) == 0.5 && a[k] == b[k] && b[k] == c[k]);
    }
    notPlanar += !shared;
    for (int v : key)
    {
      interiorVertexOnBoundary += v >= nb;
    }
  }
  std::printf("  boundary area %.15f (6 expected), faces off a cube face: %d\n", area, notPlanar);
  Check(std::abs(area - 6.0) < 1e-12 && notPlanar == 0 && interiorVertexOnBoundary == 0,
    "the boundary faces still cover the cube's faces exactly (area 6 to 1e-12), only boundary vertices on them");
  const test::MeshValidity v = test::CheckMesh(mesh, cube);
  Check(v.nonPositiveTets == 0 && std::abs(v.totalVolume - 1.0) < 1e-12, "positive tets, volume 1 (1e-12)");
}

} // namespace

int main()
{
  if (test::Reduced())
  {
    std::printf("reduced (ODT_TEST_REDUCED): half the random and interior points, 30 of 60 driver iterations\n");
  }
  TestLockedSlivers();
  TestRandomDelaunay();
  TestDriver();
  TestSliding();
  std::printf("%d failure(s)\n", odt::test::Failures());
  return odt::test::Failures() == 0 ? 0 : 1;
}
