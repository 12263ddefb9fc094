// SPDX-License-Identifier: BSD-3-Clause
// The mesh optimiser (odtOptimizeMesh.h) on TetGen's quality meshes
// (-pq1.414, as a user would bring them):
//  - the boundary faces of the output are the input's, bit for bit (the same
//    coordinate triples), and so are the region interfaces;
//  - every tet has a positive volume and the volume is the input's
//    (relative 1e-12);
//  - the quality improves: mean radius ratio up, fewer tets below 20°, the
//    smallest dihedral angle up;
//  - the same input and seed give the same mesh;
//  - bad input is refused with a reason: no tets, an inverted tet, a face of
//    three tets, a non-manifold boundary, coincident points, bad parameters;
//    unused points are left out.
#include "odtMeshFaces.h"
#include "odtOptimizeMesh.h"
#include "odtQuality.h"
#include "odtTetGenCall.h"
#include "odtTestShapes.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <set>
#include <string>

using namespace odt;
using odt::test::Check;

namespace
{

using Coordinates = std::array<double, 9>;

/// A face as its three vertices' coordinates, in a canonical vertex order:
/// equal exactly when the same three points, bit for bit.
Coordinates FaceKey(const std::vector<Vec3>& points, std::array<int, 3> f)
{
  std::array<std::array<double, 3>, 3> v;
  for (int k = 0; k < 3; ++k)
  {
    v[k] = { points[f[k]][0], points[f[k]][1], points[f[k]][2] };
  }
  std::sort(v.begin(), v.end());
  return { v[0][0], v[0][1], v[0][2], v[1][0], v[1][1], v[1][2], v[2][0], v[2][1], v[2][2] };
}

/// The faces used by one tet, and those between tets of different regions
/// (`regionOf` per tet; null: none), as coordinate keys.
void Faces(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const std::vector<int>* regionOf, std::set<Coordinates>& boundary, std::set<Coordinates>& interfaces)
{
  std::vector<MeshFace> faces;
  std::string error;
  if (!CollectFaces(tets, faces, error))
  {
    std::printf("  %s\n", error.c_str());
    return;
  }
  for (const MeshFace& f : faces)
  {
    if (f.other < 0)
    {
      boundary.insert(FaceKey(points, f.vertices));
    }
    else if (regionOf && (*regionOf)[f.tet] != (*regionOf)[f.other])
    {
      interfaces.insert(FaceKey(points, f.vertices));
    }
  }
}

/// TetGen's quality mesh of `boundary`: radius-edge ratio 1.414 (the -q
/// bound users pass), tets below `maxVolume`.
MeshOptimizerInput TetGenInput(const SurfaceMesh& boundary, double maxVolume)
{
  // Reduced (the sanitizer tier): tets up to 3 times larger (a third of the
  // points).
  maxVolume *= test::Reduced() ? 3.0 : 1.0;
  const std::string switches = "pq1.414a" + std::to_string(maxVolume) + "Q";
  TetMesh mesh;
  const std::string error = detail::TetGenMesh(switches.c_str(), boundary, mesh);
  if (!error.empty())
  {
    std::printf("  TetGen failed: %s\n", error.c_str());
  }
  return MeshOptimizerInput{ mesh.points, mesh.tets, {} };
}

/// Regions by the side of the plane x = 0 the centroid is on: a jagged
/// interface through the mesh, as a segmentation gives.
std::vector<int> HalfRegions(const MeshOptimizerInput& in)
{
  std::vector<int> regions;
  for (const Tetrahedron& t : in.tets)
  {
    const double x = in.points[t[0]][0] + in.points[t[1]][0] + in.points[t[2]][0] + in.points[t[3]][0];
    regions.push_back(x < 0.0 ? 7 : 11);
  }
  return regions;
}

MeshOptimizerParameters QuickParameters()
{
  MeshOptimizerParameters p;
  p.stages.optimizer = Optimizer::LBFGS;
  p.stages.maxIterations = test::Reduced() ? 20 : 60;
  return p;
}

void CheckOutput(const char* what, const MeshOptimizerInput& in, const MeshOptimizerResult& r)
{
  const std::string label = what;
  Check(r.error.empty(), (label + ": no error (got '" + r.error + "')").c_str());
  const TetMesh& out = r.mesher.mesh;
  const QualitySummary after = SummarizeQuality(out);
  std::printf("  %s: %zu -> %zu points, %zu -> %zu tets, %d boundary and %d interface faces, %d locked interior\n",
    what, in.points.size(), out.points.size(), in.tets.size(), out.tets.size(), r.boundaryFaces, r.interfaceFaces,
    r.lockedInteriorVertices);
  std::printf("  %s: mean radius ratio %.4f -> %.4f, dihedral %.2f-%.2f -> %.2f-%.2f, below 20° %d -> %d, "
              "volume %.15f -> %.15f\n",
    what, r.input.meanRadiusRatio, after.meanRadiusRatio, r.input.minDihedral, r.input.maxDihedral,
    after.minDihedral, after.maxDihedral, r.input.slivers20, after.slivers20, r.inputVolume, after.totalVolume);
  Check(after.nonPositive == 0, (label + ": every tet has a positive volume").c_str());
  Check(std::abs(after.totalVolume - r.inputVolume) <= 1e-12 * r.inputVolume,
    (label + ": the volume is the input's (relative 1e-12)").c_str());
  // Interfaces of the output: between tets whose centroids are on different
  // sides of the input's interfaces; compared through the constraints'
  // coordinates instead: every input interface face must be an output face.
  std::set<Coordinates> inBoundary, inInterfaces, outBoundary, outInterfaces;
  Faces(in.points, in.tets, in.regions.empty() ? nullptr : &in.regions, inBoundary, inInterfaces);
  Faces(out.points, out.tets, nullptr, outBoundary, outInterfaces);
  Check(inBoundary == outBoundary,
    (label + ": the boundary faces are the input's, bit for bit (" + std::to_string(outBoundary.size()) + " vs " +
      std::to_string(inBoundary.size()) + ")")
      .c_str());
  if (!inInterfaces.empty())
  {
    std::set<Coordinates> outFaces;
    for (const Tetrahedron& t : out.tets)
    {
      for (int f = 0; f < 4; ++f)
      {
        outFaces.insert(FaceKey(out.points, { t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4] }));
      }
    }
    int missing = 0;
    for (const Coordinates& c : inInterfaces)
    {
      missing += !outFaces.count(c);
    }
    Check(missing == 0,
      (label + ": every interface face of the input is a face of the output, bit for bit (" +
        std::to_string(missing) + " of " + std::to_string(inInterfaces.size()) + " missing)")
        .c_str());
  }
  // The locked vertices are the input's, unmoved, in input order.
  bool unmoved = true;
  for (int i = 0; i < out.numberOfBoundaryPoints; ++i)
  {
    unmoved = unmoved && r.source[i] >= 0 && out.points[i] == in.points[r.source[i]];
  }
  Check(unmoved, (label + ": the locked vertices are first and unmoved").c_str());
}

void TestCube()
{
  std::printf("--- TetGen -pq1.414 mesh of the cube, global ODT + sliver + improvement (the defaults)\n");
  const MeshOptimizerInput in = TetGenInput(test::GridCube(4, -0.5, 0.5), 2e-4);
  MeshOptimizerParameters p;
  p.stages.globalRounds = test::Reduced() ? 2 : 5;
  const MeshOptimizerResult r = OptimizeMesh(in, UniformDensity(), p);
  CheckOutput("cube", in, r);
  const QualitySummary after = SummarizeQuality(r.mesher.mesh);
  Check(after.meanRadiusRatio > r.input.meanRadiusRatio + 0.02,
    "cube: the mean radius ratio improves by more than 0.02");
  Check(after.slivers20 < r.input.slivers20, "cube: fewer tets below 20°");
  Check(after.minDihedral > r.input.minDihedral, "cube: the smallest dihedral angle is larger");
  Check(r.interfaceFaces == 0, "cube: no region array, no interface");

  std::printf("--- the same input and seed, L-BFGS only: the same mesh\n");
  const MeshOptimizerResult a = OptimizeMesh(in, UniformDensity(), QuickParameters());
  const MeshOptimizerResult b = OptimizeMesh(in, UniformDensity(), QuickParameters());
  Check(a.error.empty() && a.mesher.mesh.points == b.mesher.mesh.points && a.mesher.mesh.tets == b.mesher.mesh.tets,
    "the same input gives the same mesh");
}

void TestRegions()
{
  std::printf("--- two regions (x < 0, x > 0) in a TetGen mesh of the L-shape\n");
  MeshOptimizerInput in = TetGenInput(test::LShape(0.5), 3e-4);
  in.regions = HalfRegions(in);
  const MeshOptimizerResult r = OptimizeMesh(in, UniformDensity(), QuickParameters());
  CheckOutput("L-shape, regions", in, r);
  Check(r.interfaceFaces > 0, "L-shape: the regions have an interface");
}

void TestTorusImprovement()
{
  std::printf("--- TetGen -pq1.414 mesh of the torus (non-convex), L-BFGS + sliver + improvement\n");
  const MeshOptimizerInput in = TetGenInput(test::Torus(0.5), 2e-4);
  const MeshOptimizerResult r = OptimizeMesh(in, UniformDensity(), QuickParameters());
  CheckOutput("torus", in, r);
  Check(SummarizeQuality(r.mesher.mesh).meanRadiusRatio > r.input.meanRadiusRatio,
    "torus: the mean radius ratio improves");
}

/// Every tet of `in` positively oriented.
void Orient(MeshOptimizerInput& in)
{
  for (Tetrahedron& t : in.tets)
  {
    const Vec3& a = in.points[t[0]];
    if ((in.points[t[1]] - a).dot((in.points[t[2]] - a).cross(in.points[t[3]] - a)) < 0)
    {
      std::swap(t[2], t[3]);
    }
  }
}

/// A tiny valid mesh: two tets sharing a face.
MeshOptimizerInput TwoTets()
{
  MeshOptimizerInput in;
  in.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.6, 0.6, 0.6 } };
  in.tets = { { 0, 1, 2, 3 }, { 1, 2, 3, 4 } };
  Orient(in);
  return in;
}

void Refused(const char* what, const MeshOptimizerInput& in, const char* expected,
  const MeshOptimizerParameters& p = MeshOptimizerParameters())
{
  const MeshOptimizerResult r = OptimizeMesh(in, UniformDensity(), p);
  std::printf("  %s: '%s'\n", what, r.error.c_str());
  Check(r.error.find(expected) != std::string::npos && r.mesher.mesh.tets.empty(),
    (std::string(what) + ": refused, the reason says '" + expected + "', no mesh").c_str());
}

void TestBadInput()
{
  std::printf("--- bad input\n");
  Refused("no tetrahedra", MeshOptimizerInput{ { { 0, 0, 0 } }, {}, {} }, "no tetrahedra");

  MeshOptimizerInput inverted = TwoTets();
  std::swap(inverted.tets[1][2], inverted.tets[1][3]);
  Refused("an inverted tet", inverted, "1 inverted");

  MeshOptimizerInput three = TwoTets();
  three.points.push_back({ 0.5, 0.5, -0.7 });
  three.tets.push_back({ 1, 2, 3, 5 });
  Orient(three);
  Refused("a face of three tets", three, "shared by 3 tetrahedra");

  // Two tets touching at one vertex: every edge is in two boundary faces,
  // but the vertex has two fans.
  MeshOptimizerInput bowtie;
  bowtie.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, -1 } };
  bowtie.tets = { { 0, 1, 2, 3 }, { 0, 5, 4, 6 } };
  Orient(bowtie);
  Refused("two tets touching at a vertex", bowtie, "not manifold at vertex");

  // Two unit tets, the second shifted into the first: their boundaries
  // cross, the domain is not what the tets say.
  MeshOptimizerInput overlap;
  overlap.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (int k = 0; k < 4; ++k)
  {
    overlap.points.push_back(overlap.points[k] + Vec3(0.2, 0.2, 0.2));
  }
  overlap.tets = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  Orient(overlap);
  Refused("overlapping tets", overlap, "self-intersection");

  MeshOptimizerInput coincident = TetGenInput(test::GridCube(2, -0.5, 0.5), 1e-2);
  coincident.points.push_back(coincident.points[coincident.tets[0][0]]);
  coincident.tets[0][0] = static_cast<int>(coincident.points.size()) - 1;
  Refused("coincident points", coincident, "coincide");

  MeshOptimizerParameters bad;
  bad.stages.sliverAngleBound = 90.0;
  Refused("a bad parameter", TwoTets(), "SliverAngleBound", bad);

  std::printf("--- an unused point is left out\n");
  MeshOptimizerInput unused = TetGenInput(test::GridCube(2, -0.5, 0.5), 1e-2);
  unused.points.push_back({ 3, 3, 3 });
  const MeshOptimizerResult r = OptimizeMesh(unused, UniformDensity(), QuickParameters());
  Check(r.error.empty() && r.unusedPoints == 1, "the unused point is counted and the mesh optimised");
}

} // namespace

int main()
{
  if (test::Reduced())
  {
    std::printf("reduced (ODT_TEST_REDUCED): TetGen inputs with a third of the points, 20 of 60 L-BFGS iterations, "
                "2 of 5 global rounds\n");
  }
  TestCube();
  TestRegions();
  TestTorusImprovement();
  TestBadInput();
  std::printf("%d failure(s)\n", odt::test::Failures());
  return odt::test::Failures() == 0 ? 0 : 1;
}
