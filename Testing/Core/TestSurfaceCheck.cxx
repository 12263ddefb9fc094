// SPDX-License-Identifier: BSD-3-Clause
// Tests odt::CheckAndRepairSurface and odt::SignedVolume on small surfaces
// built in code: valid solids (including nested ones) and every failure mode.
#include "odtSurfaceCheck.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{

using odt::SurfaceMesh;
using odt::SurfaceReport;
using odt::Triangle;
using odt::Vec3;

int failures = 0;

void Expect(bool condition, const std::string& what)
{
  std::printf("  [%s] %s\n", condition ? "ok" : "FAILED", what.c_str());
  failures += condition ? 0 : 1;
}

/// Box [lo, hi] with every face split into n x n squares (two triangles
/// each), sharing vertices along the edges, normals facing outward.
SurfaceMesh MakeBox(const Vec3& lo, const Vec3& hi, int n)
{
  SurfaceMesh box;
  std::map<std::array<int, 3>, int> indexOfLatticePoint;
  const auto vertex = [&](std::array<int, 3> lattice) {
    const auto found = indexOfLatticePoint.find(lattice);
    if (found != indexOfLatticePoint.end())
    {
      return found->second;
    }
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis)
    {
      p[axis] = lo[axis] + (hi[axis] - lo[axis]) * lattice[axis] / n;
    }
    box.points.push_back(p);
    return indexOfLatticePoint[lattice] = static_cast<int>(box.points.size()) - 1;
  };
  for (int normalAxis = 0; normalAxis < 3; ++normalAxis)
  {
    // e_u x e_v = e_normal, so counter-clockwise in (u, v) faces +normal.
    const int u = (normalAxis + 1) % 3;
    const int v = (normalAxis + 2) % 3;
    for (const int side : { 0, n })
    {
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          std::array<int, 4> quad{};
          const int corners[4][2] = { { i, j }, { i + 1, j }, { i + 1, j + 1 }, { i, j + 1 } };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> lattice{};
            lattice[normalAxis] = side;
            lattice[u] = corners[c][0];
            lattice[v] = corners[c][1];
            quad[c] = vertex(lattice);
          }
          if (side == n)
          {
            box.triangles.push_back({ quad[0], quad[1], quad[2] });
            box.triangles.push_back({ quad[0], quad[2], quad[3] });
          }
          else
          {
            box.triangles.push_back({ quad[0], quad[2], quad[1] });
            box.triangles.push_back({ quad[0], quad[3], quad[2] });
          }
        }
      }
    }
  }
  return box;
}

SurfaceMesh MakeUnitCube()
{
  return MakeBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 1);
}

/// One surface made of both inputs; points with identical coordinates become one point.
SurfaceMesh Merge(const SurfaceMesh& first, const SurfaceMesh& second)
{
  SurfaceMesh merged;
  std::map<std::array<double, 3>, int> indexOfPosition;
  for (const SurfaceMesh* part : { &first, &second })
  {
    std::vector<int> newIndex;
    for (const Vec3& p : part->points)
    {
      const std::array<double, 3> key{ p.x(), p.y(), p.z() };
      const auto found = indexOfPosition.find(key);
      if (found != indexOfPosition.end())
      {
        newIndex.push_back(found->second);
        continue;
      }
      merged.points.push_back(p);
      newIndex.push_back(indexOfPosition[key] = static_cast<int>(merged.points.size()) - 1);
    }
    for (const Triangle& t : part->triangles)
    {
      merged.triangles.push_back({ newIndex[t[0]], newIndex[t[1]], newIndex[t[2]] });
    }
  }
  return merged;
}

void FlipTriangles(SurfaceMesh& surface)
{
  for (Triangle& t : surface.triangles)
  {
    std::swap(t[1], t[2]);
  }
}

SurfaceMesh MakeOctahedron()
{
  SurfaceMesh octahedron;
  octahedron.points = { Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0),
    Vec3(0, 0, 1), Vec3(0, 0, -1) };
  octahedron.triangles = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 },
    { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  return octahedron;
}

/// Unit sphere: an icosahedron whose triangles are split in four
/// `subdivisions` times, with the new points projected onto the sphere.
SurfaceMesh MakeIcosphere(int subdivisions)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  SurfaceMesh sphere;
  sphere.points = { Vec3(-1, g, 0), Vec3(1, g, 0), Vec3(-1, -g, 0), Vec3(1, -g, 0),
    Vec3(0, -1, g), Vec3(0, 1, g), Vec3(0, -1, -g), Vec3(0, 1, -g), Vec3(g, 0, -1),
    Vec3(g, 0, 1), Vec3(-g, 0, -1), Vec3(-g, 0, 1) };
  for (Vec3& p : sphere.points)
  {
    p.normalize();
  }
  sphere.triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 },
    { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int level = 0; level < subdivisions; ++level)
  {
    std::map<std::pair<int, int>, int> midpointOfEdge;
    const auto midpoint = [&](int a, int b) {
      const std::pair<int, int> edge(std::min(a, b), std::max(a, b));
      const auto found = midpointOfEdge.find(edge);
      if (found != midpointOfEdge.end())
      {
        return found->second;
      }
      sphere.points.push_back((sphere.points[a] + sphere.points[b]).normalized());
      return midpointOfEdge[edge] = static_cast<int>(sphere.points.size()) - 1;
    };
    std::vector<Triangle> refined;
    for (const Triangle& t : sphere.triangles)
    {
      const int ab = midpoint(t[0], t[1]);
      const int bc = midpoint(t[1], t[2]);
      const int ca = midpoint(t[2], t[0]);
      refined.push_back({ t[0], ab, ca });
      refined.push_back({ t[1], bc, ab });
      refined.push_back({ t[2], ca, bc });
      refined.push_back({ ab, bc, ca });
    }
    sphere.triangles = std::move(refined);
  }
  return sphere;
}

/// Every directed edge is used once and its reverse once: a consistent orientation.
bool IsConsistentlyOriented(const SurfaceMesh& surface)
{
  std::set<std::pair<int, int>> directedEdges;
  for (const Triangle& t : surface.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!directedEdges.insert({ t[k], t[(k + 1) % 3] }).second)
      {
        return false;
      }
    }
  }
  for (const auto& [from, to] : directedEdges)
  {
    if (directedEdges.count({ to, from }) == 0)
    {
      return false;
    }
  }
  return true;
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

SurfaceReport Check(const std::string& title, SurfaceMesh& surface)
{
  const SurfaceReport report = odt::CheckAndRepairSurface(surface);
  std::printf("%s: ok=%d message=\"%s\"\n", title.c_str(), report.ok ? 1 : 0,
    report.message.c_str());
  for (const std::string& warning : report.warnings)
  {
    std::printf("  warning: %s\n", warning.c_str());
  }
  return report;
}

void ExpectValid(const std::string& title, SurfaceMesh surface, double expectedVolume)
{
  const SurfaceMesh original = surface;
  const SurfaceReport report = Check(title, surface);
  Expect(report.ok && report.message.empty(), "accepted");
  Expect(!report.flipped && report.reorientedTriangles == 0 && report.warnings.empty(),
    "no repair needed");
  Expect(surface.triangles == original.triangles, "triangles unchanged");
  Expect(std::abs(report.enclosedVolume - expectedVolume) < 1e-9 * expectedVolume,
    "enclosed volume " + std::to_string(report.enclosedVolume));
}

void ExpectFailure(const std::string& title, SurfaceMesh surface, const std::string& expected)
{
  const SurfaceMesh original = surface;
  const SurfaceReport report = Check(title, surface);
  Expect(!report.ok, "rejected");
  Expect(Contains(report.message, expected), "message mentions \"" + expected + "\"");
  Expect(surface.triangles == original.triangles, "surface left untouched");
}

void TestValidSurfaces()
{
  ExpectValid("unit cube", MakeUnitCube(), 1.0);
  ExpectValid("subdivided cube", MakeBox(Vec3(-1, -1, -1), Vec3(1, 1, 1), 4), 8.0);
  ExpectValid("octahedron", MakeOctahedron(), 4.0 / 3.0);
  ExpectValid("cube far from the origin",
    MakeBox(Vec3(1e6, 1e6, 1e6), Vec3(1e6 + 1, 1e6 + 1, 1e6 + 1), 3), 1.0);

  // A finely subdivided cube in a general orientation: its flat faces are
  // coplanar only up to rounding, so the orientation of neighbouring
  // triangles cannot be certified by the floating-point filter and must be
  // decided exactly (a regression: they used to be reported as
  // self-intersecting, rejecting every rotated CAD part).
  SurfaceMesh rotated = MakeBox(Vec3(-1, -1, -1), Vec3(1, 1, 1), 20);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (Vec3& p : rotated.points)
  {
    p = rotation * p;
  }
  ExpectValid("rotated subdivided cube", rotated, 8.0);

  // A concave solid: the centre of the top face pushed halfway down. It is a
  // corner of 6 of the 8 top triangles (area 1/8 each), and the dent under
  // each is area * mean corner depth = 1/8 * 0.5/3, so 1/8 in all.
  SurfaceMesh dented = MakeBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  for (Vec3& p : dented.points)
  {
    if (p.isApprox(Vec3(0.5, 0.5, 1.0)))
    {
      p.z() = 0.5;
    }
  }
  ExpectValid("dented cube", dented, 1.0 - 1.0 / 8.0);

  SurfaceMesh twoCubes = Merge(MakeUnitCube(), MakeBox(Vec3(2, 0, 0), Vec3(3, 1, 1), 2));
  const SurfaceReport twoCubesReport = Check("two separate cubes", twoCubes);
  Expect(twoCubesReport.ok && twoCubesReport.components == 2, "accepted, 2 components");
  Expect(std::abs(twoCubesReport.enclosedVolume - 2.0) < 1e-12, "enclosed volume 2");
}

void TestSignedVolume()
{
  std::printf("SignedVolume\n");
  Expect(std::abs(odt::SignedVolume(MakeUnitCube()) - 1.0) < 1e-12, "unit cube: 1");
  Expect(std::abs(odt::SignedVolume(MakeBox(Vec3(-1, -1, -1), Vec3(1, 1, 1), 1)) - 8.0) < 1e-12,
    "(-1, 1)^3 cube: 8");
  SurfaceMesh insideOut = MakeUnitCube();
  FlipTriangles(insideOut);
  Expect(std::abs(odt::SignedVolume(insideOut) + 1.0) < 1e-12, "inside-out unit cube: -1");
}

void TestFailures()
{
  ExpectFailure("no points", SurfaceMesh{}, "empty");
  SurfaceMesh noTriangles = MakeUnitCube();
  noTriangles.triangles.clear();
  ExpectFailure("no triangles", noTriangles, "empty");

  SurfaceMesh nanPoint = MakeUnitCube();
  nanPoint.points[3].y() = std::nan("");
  ExpectFailure("NaN point", nanPoint, "non-finite");
  SurfaceMesh infPoint = MakeUnitCube();
  infPoint.points[5].x() = HUGE_VAL;
  ExpectFailure("infinite point", infPoint, "non-finite");

  SurfaceMesh outOfRange = MakeUnitCube();
  outOfRange.triangles[4][1] = 8;
  ExpectFailure("index out of range", outOfRange, "out of range");
  SurfaceMesh negativeIndex = MakeUnitCube();
  negativeIndex.triangles[0][2] = -1;
  ExpectFailure("negative index", negativeIndex, "out of range");
  SurfaceMesh repeatedIndex = MakeUnitCube();
  repeatedIndex.triangles[2][2] = repeatedIndex.triangles[2][0];
  ExpectFailure("index repeated in a triangle", repeatedIndex, "repeated");

  // A new point on top of an existing one makes a zero-area triangle.
  SurfaceMesh degenerate = MakeUnitCube();
  degenerate.points.push_back(degenerate.points[degenerate.triangles[6][0]]);
  degenerate.triangles[6][1] = static_cast<int>(degenerate.points.size()) - 1;
  SurfaceMesh degenerateCopy = degenerate;
  ExpectFailure("degenerate triangle", degenerate, "degenerate");
  Expect(odt::CheckAndRepairSurface(degenerateCopy).degenerateTriangles == 1,
    "1 degenerate triangle");

  SurfaceMesh unusedPoint = MakeUnitCube();
  unusedPoint.points.push_back(Vec3(100, 100, 100));
  const SurfaceReport unusedReport = Check("cube with an unused point", unusedPoint);
  Expect(unusedReport.ok, "unused points are fine");

  SurfaceMesh open = MakeUnitCube();
  open.triangles.pop_back();
  SurfaceMesh openCopy = open;
  ExpectFailure("open cube", open, "open");
  Expect(odt::CheckAndRepairSurface(openCopy).boundaryEdges == 3, "3 boundary edges");

  // Both cubes contain the edge x = y = 1, so it has four triangles.
  SurfaceMesh sharedEdge = Merge(MakeUnitCube(), MakeBox(Vec3(1, 1, 0), Vec3(2, 2, 1), 1));
  SurfaceMesh sharedEdgeCopy = sharedEdge;
  ExpectFailure("two cubes sharing an edge", sharedEdge, "non-manifold");
  Expect(odt::CheckAndRepairSurface(sharedEdgeCopy).nonManifoldEdges == 1, "1 non-manifold edge");

  SurfaceMesh fin = MakeUnitCube();
  fin.points.push_back(Vec3(-1, -1, 0.5));
  fin.triangles.push_back({ fin.triangles[0][0], fin.triangles[0][1], 8 });
  ExpectFailure("cube with a fin (three triangles on one edge)", fin, "non-manifold");

  SurfaceMesh sharedVertex = Merge(MakeUnitCube(), MakeBox(Vec3(1, 1, 1), Vec3(2, 2, 2), 1));
  SurfaceMesh sharedVertexCopy = sharedVertex;
  ExpectFailure("two cubes touching at a vertex", sharedVertex, "non-manifold vert");
  Expect(odt::CheckAndRepairSurface(sharedVertexCopy).nonManifoldVertices == 1,
    "1 non-manifold vertex");

  // The 6-vertex real projective plane: closed and manifold, not orientable.
  SurfaceMesh projectivePlane;
  projectivePlane.points = { Vec3(0, 0, 0), Vec3(1, 0.1, 0.2), Vec3(0.3, 1, 0.1), Vec3(0.2, 0.4, 1),
    Vec3(0.9, 0.8, 0.3), Vec3(0.1, 0.7, 0.8) };
  projectivePlane.triangles = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 5 }, { 0, 5, 1 },
    { 1, 2, 4 }, { 2, 3, 5 }, { 3, 4, 1 }, { 4, 5, 2 }, { 5, 1, 3 } };
  ExpectFailure("projective plane", projectivePlane, "non-orientable");

  SurfaceMesh overlapping =
    Merge(MakeUnitCube(), MakeBox(Vec3(0.5, 0.5, 0.5), Vec3(1.5, 1.5, 1.5), 1));
  SurfaceMesh overlappingCopy = overlapping;
  ExpectFailure("two overlapping cubes", overlapping, "self-intersect");
  Expect(odt::CheckAndRepairSurface(overlappingCopy).selfIntersections > 0,
    "intersections counted");

  // Cubes sharing a face area without sharing vertices touch: also rejected.
  ExpectFailure("two cubes touching along a face",
    Merge(MakeUnitCube(), MakeBox(Vec3(1, 0.25, 0.25), Vec3(2, 0.75, 0.75), 1)), "self-intersect");

  SurfaceMesh pushedThrough = MakeUnitCube();
  for (Vec3& p : pushedThrough.points)
  {
    if (p.isApprox(Vec3(1, 1, 1)))
    {
      p = Vec3(0.6, 0.7, -0.5);
    }
  }
  ExpectFailure("cube with a corner pushed through the opposite face", pushedThrough,
    "self-intersect");

  SurfaceMesh centrePushedThrough = MakeBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  for (Vec3& p : centrePushedThrough.points)
  {
    if (p.isApprox(Vec3(0.5, 0.5, 1.0)))
    {
      p.z() = -0.5;
    }
  }
  ExpectFailure("cube with the top centre pushed through the bottom", centrePushedThrough,
    "self-intersect");

  // The top centre slid sideways, within the top plane, past a neighbour:
  // triangles of the top face fold over each other.
  SurfaceMesh folded = MakeBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  for (Vec3& p : folded.points)
  {
    if (p.isApprox(Vec3(0.5, 0.5, 1.0)))
    {
      p.x() = 0.9;
      p.y() = 0.05;
    }
  }
  ExpectFailure("cube with a coplanar fold in the top face", folded, "self-intersect");
}

void TestRepairs()
{
  SurfaceMesh insideOut = MakeUnitCube();
  FlipTriangles(insideOut);
  const SurfaceReport insideOutReport = Check("inside-out cube", insideOut);
  Expect(insideOutReport.ok && insideOutReport.flipped, "accepted and flipped");
  Expect(insideOutReport.reorientedTriangles == 0, "no triangle re-oriented individually");
  Expect(std::abs(odt::SignedVolume(insideOut) - 1.0) < 1e-12 &&
      std::abs(insideOutReport.enclosedVolume - 1.0) < 1e-12,
    "positive volume afterwards");
  Expect(insideOut.triangles == MakeUnitCube().triangles, "orientation as built");

  for (const int n : { 1, 4 })
  {
    SurfaceMesh mixed = MakeBox(Vec3(0, 0, 0), Vec3(1, 1, 1), n);
    for (const int t : { 0, 5, 9 })
    {
      std::swap(mixed.triangles[t][1], mixed.triangles[t][2]);
    }
    const std::string title =
      "cube (" + std::to_string(mixed.triangles.size()) + " triangles) with 3 flipped";
    const SurfaceReport mixedReport = Check(title, mixed);
    Expect(mixedReport.ok && !mixedReport.flipped, "accepted, not flipped as a whole");
    Expect(mixedReport.reorientedTriangles == 3, "3 triangles re-oriented");
    Expect(IsConsistentlyOriented(mixed), "consistent afterwards");
    Expect(std::abs(odt::SignedVolume(mixed) - 1.0) < 1e-12, "volume 1 afterwards");
  }

  // A majority flipped: the 3 unflipped ones are re-oriented, then all is flipped.
  SurfaceMesh mostlyFlipped = MakeUnitCube();
  FlipTriangles(mostlyFlipped);
  for (const int t : { 1, 2, 7 })
  {
    std::swap(mostlyFlipped.triangles[t][1], mostlyFlipped.triangles[t][2]);
  }
  const SurfaceReport mostlyReport = Check("cube with 9 of 12 triangles flipped", mostlyFlipped);
  Expect(mostlyReport.ok && mostlyReport.flipped && mostlyReport.reorientedTriangles == 3,
    "3 re-oriented, then flipped");
  Expect(mostlyFlipped.triangles == MakeUnitCube().triangles, "orientation as built");

  // Hollow box: the inner box bounds a cavity, so it must face inward.
  SurfaceMesh hollow = Merge(MakeBox(Vec3(-1, -1, -1), Vec3(1, 1, 1), 2),
    MakeBox(Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, 0.5), 1));
  const SurfaceReport hollowReport = Check("hollow box, both parts facing out", hollow);
  Expect(hollowReport.ok && hollowReport.flipped && hollowReport.components == 2,
    "accepted, cavity flipped");
  Expect(std::abs(hollowReport.enclosedVolume - 7.0) < 1e-12 &&
      std::abs(odt::SignedVolume(hollow) - 7.0) < 1e-12,
    "volume 8 - 1 = 7");

  SurfaceMesh hollowInsideOut = hollow;
  FlipTriangles(hollowInsideOut);
  const SurfaceReport hollowInsideOutReport = Check("hollow box inside out", hollowInsideOut);
  Expect(hollowInsideOutReport.ok && hollowInsideOutReport.flipped &&
      hollowInsideOut.triangles == hollow.triangles,
    "accepted, both parts flipped back");

  SurfaceMesh island = Merge(Merge(MakeBox(Vec3(-3, -3, -3), Vec3(3, 3, 3), 1),
                               MakeBox(Vec3(-2, -2, -2), Vec3(2, 2, 2), 1)),
    MakeBox(Vec3(-1, -1, -1), Vec3(1, 1, 1), 1));
  const SurfaceReport islandReport = Check("solid island in a cavity", island);
  Expect(islandReport.ok && islandReport.components == 3, "accepted, 3 components");
  Expect(std::abs(islandReport.enclosedVolume - (216.0 - 64.0 + 8.0)) < 1e-9,
    "volume 216 - 64 + 8 = 160");
}

void TestLargeSphere()
{
  for (const int subdivisions : { 5, 6 })
  {
    SurfaceMesh sphere = MakeIcosphere(subdivisions);
    const auto start = std::chrono::steady_clock::now();
    const SurfaceReport report = odt::CheckAndRepairSurface(sphere);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("icosphere, %zu triangles: ok=%d, %.3f s\n", sphere.triangles.size(),
      report.ok ? 1 : 0, seconds);
    Expect(report.ok && report.warnings.empty(), "accepted without repair");
    Expect(std::abs(report.enclosedVolume - 4.0 / 3.0 * M_PI) < 1e-2, "volume close to 4/3 pi");
  }
}

} // namespace

int main()
{
  TestValidSurfaces();
  TestSignedVolume();
  TestFailures();
  TestRepairs();
  TestLargeSphere();
  if (failures > 0)
  {
    std::printf("%d checks FAILED\n", failures);
    return 1;
  }
  std::printf("all checks passed\n");
  return 0;
}
