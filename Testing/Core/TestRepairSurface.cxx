// SPDX-License-Identifier: BSD-3-Clause
// Tests odt::RepairSurface (odtRepairSurface.h) on broken surfaces made in
// code. Each repaired surface must pass the project's own check
// (CheckAndRepairSurface: closed, manifold, no self-intersection), already
// oriented outward (the check re-orients nothing), lie within the tolerance
// of the input (the report's SurfaceDistance, and where the shape is known,
// an independent analytic distance), and report the counts of what was done.
#include "odtRepairSurface.h"
#include "odtSurfaceCheck.h"
#include "odtTestShapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
using odt::SurfaceMesh;
using odt::SurfaceRepairParameters;
using odt::RepairedSurface;
using odt::Triangle;
using odt::Vec3;
using odt::test::Check;

constexpr double Pi = 3.14159265358979323846;

void Print(const char* name, const RepairedSurface& r)
{
  std::printf("%s: %s\n", name, r.report.error.empty() ? odt::DescribeRepair(r.report).c_str() : r.report.error.c_str());
}

/// Closed, manifold, free of self-intersections, already outward (the
/// check turns nothing), and enclosing a positive volume; returns it.
double CheckValid(const RepairedSurface& r, const char* name)
{
  SurfaceMesh copy = r.surface;
  const odt::SurfaceReport check = odt::CheckAndRepairSurface(copy);
  std::printf("  %s: %zu points, %zu triangles, check '%s', re-oriented %d, flipped %d, volume %.6g\n", name,
    r.surface.points.size(), r.surface.triangles.size(), check.message.c_str(), check.reorientedTriangles,
    check.flipped ? 1 : 0, check.enclosedVolume);
  Check(r.report.error.empty(), "no error");
  Check(check.ok, "closed, manifold, no self-intersection (CheckAndRepairSurface)");
  Check(check.reorientedTriangles == 0 && !check.flipped, "oriented outward as returned");
  return check.enclosedVolume;
}

void CheckDistance(const RepairedSurface& r, const SurfaceRepairParameters& p)
{
  std::printf("  SurfaceDistance %.3g (tolerance %.3g)\n", r.report.surfaceDistance, p.tolerance);
  Check(r.report.surfaceDistance <= p.tolerance, "SurfaceDistance within the tolerance");
}

/// `s` without the triangles whose centroid satisfies `cut`, unused points kept.
template <typename Cut>
SurfaceMesh Without(const SurfaceMesh& s, Cut cut)
{
  SurfaceMesh out;
  out.points = s.points;
  for (const Triangle& t : s.triangles)
  {
    if (!cut((s.points[t[0]] + s.points[t[1]] + s.points[t[2]]) / 3.0))
    {
      out.triangles.push_back(t);
    }
  }
  return out;
}

void TestValidUntouched()
{
  std::printf("Auto on a valid surface: the input, bit for bit, no step run\n");
  const SurfaceMesh sphere = odt::test::Icosphere(3);
  const RepairedSurface r = odt::RepairSurface(sphere, SurfaceRepairParameters());
  Check(r.report.untouched && r.report.error.empty(), "untouched, no error");
  Check(r.surface.points == sphere.points && r.surface.triangles == sphere.triangles, "output identical to input");
  Check(r.report.summary.empty() && r.report.holesFilled == 0 && r.report.facesDiscarded == 0, "nothing reported");
  SurfaceMesh inward = sphere;
  for (Triangle& t : inward.triangles)
  {
    std::swap(t[1], t[2]);
  }
  const RepairedSurface ri = odt::RepairSurface(inward, SurfaceRepairParameters());
  Check(ri.report.untouched && ri.surface.triangles == inward.triangles, "inside-out valid sphere: untouched too");
  SurfaceRepairParameters off;
  off.mode = SurfaceRepairParameters::Mode::Off;
  SurfaceMesh broken = Without(sphere, [](const Vec3& c) { return c.z() > 0.9; });
  const RepairedSurface ro = odt::RepairSurface(broken, off);
  Check(ro.report.untouched && ro.surface.triangles == broken.triangles, "Off: a broken surface is returned as is");
}

void TestHoles()
{
  std::printf("Sphere with a pin hole, a curved hole and an open base: three faired caps\n");
  const SurfaceMesh sphere = odt::test::Icosphere(4);
  bool pinDone = false;
  SurfaceMesh holed;
  holed.points = sphere.points;
  for (const Triangle& t : sphere.triangles)
  {
    const Vec3 c = (sphere.points[t[0]] + sphere.points[t[1]] + sphere.points[t[2]]) / 3.0;
    const bool pin = !pinDone && c.x() > 0.95;
    pinDone = pinDone || pin;
    const bool curved = c.normalized().dot(Vec3(0, 1, 0)) > std::cos(30.0 * Pi / 180.0);
    const bool base = c.z() < -0.6;
    if (!pin && !curved && !base)
    {
      holed.triangles.push_back(t);
    }
  }
  SurfaceRepairParameters p;
  const RepairedSurface r = odt::RepairSurface(holed, p);
  Print("holes", r);
  const double volume = CheckValid(r, "holes");
  CheckDistance(r, p);
  Check(!r.report.wrapped, "repaired locally (no wrap)");
  Check(r.report.holesFilled == 3, "HolesFilled = 3");
  // Not a flat fan: a flat cap over the 30° hole sags 1 - cos 30° = 0.134
  // below the sphere; the faired cap keeps its points nearer the sphere
  // there (the base's cap is flat-ish by nature: not tested).
  double lowest = 1.0;
  for (const Vec3& q : r.surface.points)
  {
    if (q.normalized().dot(Vec3(0, 1, 0)) > std::cos(20.0 * Pi / 180.0))
    {
      lowest = std::min(lowest, q.norm());
    }
  }
  std::printf("  smallest radius inside 20 deg of the curved hole's centre: %.4f (flat fan: %.4f)\n", lowest,
    std::cos(30.0 * Pi / 180.0) / std::cos(0.0));
  Check(lowest > 1.0 - 0.5 * (1.0 - std::cos(30.0 * Pi / 180.0)), "the curved hole's cap bulges (sags less than half a flat fan)");
  Check(volume > 0.8 * 4.0 / 3.0 * Pi, "volume of the closed sphere, less the flat base");
}

void TestCadCracks()
{
  std::printf("CAD cube whose six faces are separate grids that miss each other by cracks\n");
  const int n = 6;
  SurfaceMesh cube;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-2e-4, 2e-4);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = static_cast<int>(cube.points.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
        {
          Vec3 q;
          q[axis] = side ? 1.0 : -1.0;
          q[u] = -1.0 + 2.0 * i / n;
          q[v] = -1.0 + 2.0 * j / n;
          // Each patch's own copy of its rim, off by a crack.
          for (int c = 0; c < 3; ++c)
          {
            q[c] += jitter(random);
          }
          cube.points.push_back(q);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
          const int a = base + i * (n + 1) + j, b = a + (n + 1), c = b + 1, d = a + 1;
          if (side)
          {
            cube.triangles.push_back({ a, b, c });
            cube.triangles.push_back({ a, c, d });
          }
          else
          {
            cube.triangles.push_back({ a, c, b });
            cube.triangles.push_back({ a, d, c });
          }
        }
    }
  }
  SurfaceRepairParameters p;
  const RepairedSurface r = odt::RepairSurface(cube, p);
  Print("cracks", r);
  const double volume = CheckValid(r, "cracks");
  CheckDistance(r, p);
  Check(!r.report.wrapped, "stitched locally (no wrap): the sharp edges are kept");
  Check(r.report.pointsMerged > 0, "points merged across the cracks");
  Check(std::abs(volume - 8.0) < 8.0 * 1e-3, "volume of the cube within 0.1%");
  int corners = 0;
  for (const Vec3& q : r.surface.points)
  {
    corners += (q.cwiseAbs() - Vec3(1, 1, 1)).cwiseAbs().maxCoeff() < 1e-3 ? 1 : 0;
  }
  Check(corners == 8, "the 8 corners are vertices");
}

void TestInterpenetratingSpheres()
{
  std::printf("Two interpenetrating spheres: their union\n");
  SurfaceMesh two;
  const Vec3 c1(-0.5, 0, 0), c2(0.5, 0, 0);
  odt::test::AddComponent(two, odt::test::Icosphere(4), c1);
  odt::test::AddComponent(two, odt::test::Icosphere(4), c2);
  SurfaceRepairParameters p;
  const RepairedSurface r = odt::RepairSurface(two, p);
  Print("spheres", r);
  const double volume = CheckValid(r, "spheres");
  CheckDistance(r, p);
  Check(r.report.wrapped, "wrapped");
  Check(r.report.intersectionsResolved > 0, "IntersectionsResolved > 0");
  Check(r.report.facesDiscarded > 0, "the inner caps are discarded");
  // Union of two unit balls at distance 1: 2·(4/3 π) − lens, lens = π(4 + 1)(2 − 1)²/12.
  const double exact = 2.0 * 4.0 / 3.0 * Pi - Pi * 5.0 / 12.0;
  // The level-4 icospheres are inscribed in the balls (their volume 0.4%
  // smaller); the wrap adds its offset band (area × 8.7e-4, +0.1%).
  const double inscribed = exact * 0.985;
  std::printf("  volume %.5f, union of the balls %.5f\n", volume, exact);
  Check(volume > inscribed && volume < exact * 1.01, "volume of the union within [-1.5%, +1%]");
  // Independent distance: every output vertex near the union's surface.
  const double diagonal = Vec3(3, 2, 2).norm();
  double worst = 0.0;
  for (const Vec3& q : r.surface.points)
  {
    const double d = std::min((q - c1).norm(), (q - c2).norm()) - 1.0;
    worst = std::max(worst, std::abs(d));
  }
  std::printf("  largest |distance| of an output vertex to the union of the balls: %.3g of the diagonal\n", worst / diagonal);
  Check(worst / diagonal < 2.0 * p.tolerance, "output vertices within 2 tolerances of the balls (icosphere chord error included)");
}

void TestBowTie()
{
  std::printf("Two cubes sharing one vertex (bow-tie)\n");
  SurfaceMesh bow = odt::test::GridCube(2, -1.0, 0.0);
  const SurfaceMesh second = odt::test::GridCube(2, 0.0, 1.0);
  // Share the corner (0, 0, 0): the second cube's copy of it becomes the first's.
  int shared = -1;
  for (int i = 0; i < static_cast<int>(bow.points.size()); ++i)
  {
    if (bow.points[i].norm() == 0.0)
    {
      shared = i;
    }
  }
  const int base = static_cast<int>(bow.points.size());
  std::vector<int> map(second.points.size());
  for (int i = 0; i < static_cast<int>(second.points.size()); ++i)
  {
    if (second.points[i].norm() == 0.0)
    {
      map[i] = shared;
    }
    else
    {
      map[i] = static_cast<int>(bow.points.size());
      bow.points.push_back(second.points[i]);
    }
  }
  (void)base;
  for (const Triangle& t : second.triangles)
  {
    bow.triangles.push_back({ map[t[0]], map[t[1]], map[t[2]] });
  }
  SurfaceRepairParameters p;
  const RepairedSurface r = odt::RepairSurface(bow, p);
  Print("bow-tie", r);
  const double volume = CheckValid(r, "bow-tie");
  CheckDistance(r, p);
  Check(r.report.nonManifoldVerticesResolved == 1, "one non-manifold vertex resolved");
  Check(volume > 2.0 * 0.99 && volume < 2.0 * 1.02, "volume of the two cubes within [-1%, +2%]");
}

void TestPatchSoup()
{
  std::printf("A soup of 500 separate patches, half of them inside out, shuffled\n");
  const SurfaceMesh sphere = odt::test::Icosphere(4); // 5120 triangles
  const int patches = 500;
  std::vector<int> order(sphere.triangles.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i)
  {
    order[i] = i;
  }
  SurfaceMesh soup;
  std::mt19937 random(3);
  int flipped = 0;
  const int per = static_cast<int>(order.size() + patches - 1) / patches;
  std::vector<SurfaceMesh> pieces;
  for (int first = 0; first < static_cast<int>(order.size()); first += per)
  {
    SurfaceMesh piece;
    const bool inward = random() % 2 == 0;
    for (int k = first; k < std::min<int>(first + per, static_cast<int>(order.size())); ++k)
    {
      const Triangle& t = sphere.triangles[order[k]];
      const int b = static_cast<int>(piece.points.size());
      for (int c = 0; c < 3; ++c)
      {
        piece.points.push_back(sphere.points[t[c]]);
      }
      piece.triangles.push_back(inward ? Triangle{ b, b + 2, b + 1 } : Triangle{ b, b + 1, b + 2 });
      flipped += inward ? 1 : 0;
    }
    pieces.push_back(piece);
  }
  std::shuffle(pieces.begin(), pieces.end(), random);
  for (const SurfaceMesh& piece : pieces)
  {
    odt::test::AddComponent(soup, piece);
  }
  std::printf("  %zu patches, %d triangles inside out\n", pieces.size(), flipped);
  SurfaceRepairParameters p;
  const RepairedSurface r = odt::RepairSurface(soup, p);
  Print("soup", r);
  CheckValid(r, "soup");
  CheckDistance(r, p);
  Check(!r.report.wrapped, "repaired locally (no wrap)");
  Check(r.surface.triangles.size() == sphere.triangles.size(), "every triangle kept");
  Check(r.report.facesReoriented == flipped, "FacesReoriented = the triangles turned inside out");
  Check(r.report.surfaceDistance == 0.0, "the input triangles themselves: distance 0");
}

void TestFlippedHalf()
{
  std::printf("A sphere whose upper half is inside out, closed: valid (the check orients it); with a hole: repaired\n");
  SurfaceMesh sphere = odt::test::Icosphere(3);
  int flipped = 0;
  for (Triangle& t : sphere.triangles)
  {
    if ((sphere.points[t[0]] + sphere.points[t[1]] + sphere.points[t[2]]).z() > 0.0)
    {
      std::swap(t[1], t[2]);
      ++flipped;
    }
  }
  SurfaceRepairParameters p;
  const RepairedSurface closed = odt::RepairSurface(sphere, p);
  Check(closed.report.untouched && closed.surface.triangles == sphere.triangles,
    "closed: untouched (CheckAndRepairSurface re-orients a consistent-able surface itself)");
  SurfaceMesh holed = Without(sphere, [](const Vec3& c) { return c.z() < -0.95; });
  const RepairedSurface r = odt::RepairSurface(holed, p);
  Print("flipped half", r);
  CheckValid(r, "flipped half");
  CheckDistance(r, p);
  Check(!r.report.wrapped && r.report.holesFilled == 1, "repaired locally, the hole filled");
  std::printf("  FacesReoriented %d, flipped %d\n", r.report.facesReoriented, flipped);
  Check(r.report.facesReoriented == flipped, "FacesReoriented = the flipped half");
}

void TestDuplicatesAndDegenerates()
{
  std::printf("A sphere with 10 duplicated triangles, 3 with a repeated vertex and 2 of zero area\n");
  SurfaceMesh s = odt::test::Icosphere(3);
  const std::size_t kept = s.triangles.size();
  for (int i = 0; i < 10; ++i)
  {
    Triangle t = s.triangles[7 * i];
    if (i % 2)
    {
      std::swap(t[1], t[2]); // an opposite duplicate
    }
    s.triangles.push_back(t);
  }
  for (int i = 0; i < 3; ++i)
  {
    s.triangles.push_back({ i, i, i + 5 });
  }
  // Zero area: three collinear points (a new midpoint of an edge).
  for (int i = 0; i < 2; ++i)
  {
    const Triangle& t = s.triangles[11 * i];
    s.points.push_back(0.5 * (s.points[t[0]] + s.points[t[1]]));
    s.triangles.push_back({ t[0], t[1], static_cast<int>(s.points.size()) - 1 });
  }
  SurfaceRepairParameters p;
  const RepairedSurface r = odt::RepairSurface(s, p);
  Print("duplicates", r);
  CheckValid(r, "duplicates");
  CheckDistance(r, p);
  Check(!r.report.wrapped, "repaired locally (no wrap)");
  Check(r.report.facesDiscarded == 15, "FacesDiscarded = 15");
  Check(r.surface.triangles.size() == kept, "the sphere's triangles remain");
}

void TestOpenSheet()
{
  std::printf("An open sheet (a flat square) encloses no volume: a clear error\n");
  SurfaceMesh sheet;
  const int n = 8;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      sheet.points.emplace_back(i / double(n), j / double(n), 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
    {
      const int a = i * (n + 1) + j;
      sheet.triangles.push_back({ a, a + n + 1, a + n + 2 });
      sheet.triangles.push_back({ a, a + n + 2, a + 1 });
    }
  const RepairedSurface r = odt::RepairSurface(sheet, SurfaceRepairParameters());
  Print("sheet", r);
  Check(!r.report.error.empty() && r.surface.triangles.empty(), "an error and no surface");
  Check(r.report.error.find("no volume") != std::string::npos, "the error says it encloses no volume");
  SurfaceMesh empty;
  Check(!odt::RepairSurface(empty, SurfaceRepairParameters()).report.error.empty(), "an empty surface: an error");
}

void TestWrapMode()
{
  std::printf("Wrap mode on a valid sphere: always wrapped\n");
  const SurfaceMesh sphere = odt::test::Icosphere(4);
  SurfaceRepairParameters p;
  p.mode = SurfaceRepairParameters::Mode::Wrap;
  const RepairedSurface r = odt::RepairSurface(sphere, p);
  Print("wrap", r);
  CheckValid(r, "wrap");
  CheckDistance(r, p);
  Check(r.report.wrapped && !r.report.untouched, "wrapped");
  Check(r.report.facesDiscarded == 0, "no input face inside the solid");
}

class Aborter : public odt::Visitor
{
public:
  bool ShouldAbort() override { return true; }
};

void TestAbortAndParameters()
{
  std::printf("Abort and parameters\n");
  SurfaceMesh two;
  odt::test::AddComponent(two, odt::test::Icosphere(3), Vec3(-0.5, 0, 0));
  odt::test::AddComponent(two, odt::test::Icosphere(3), Vec3(0.5, 0, 0));
  Aborter aborter;
  const RepairedSurface r = odt::RepairSurface(two, SurfaceRepairParameters(), &aborter);
  Check(r.report.aborted && r.report.error.empty() && r.surface.triangles.empty(), "aborted: no surface, no error");
  SurfaceRepairParameters bad;
  bad.tolerance = 0.0;
  Check(!bad.check().empty(), "tolerance 0 refused");
  bad.tolerance = 1e-3;
  bad.mode = static_cast<SurfaceRepairParameters::Mode>(3);
  Check(!bad.check().empty(), "mode 3 refused");
  Check(SurfaceRepairParameters().check().empty(), "defaults valid");
  Check(SurfaceRepairParameters().mode == SurfaceRepairParameters::Mode::Auto &&
      SurfaceRepairParameters().tolerance == 1e-3,
    "defaults: Auto, 1e-3");
}
} // namespace

int main()
{
  TestValidUntouched();
  TestHoles();
  TestCadCracks();
  TestInterpenetratingSpheres();
  TestBowTie();
  TestPatchSoup();
  TestFlippedHalf();
  TestDuplicatesAndDegenerates();
  TestOpenSheet();
  TestWrapMode();
  TestAbortAndParameters();
  std::printf("%d failure(s)\n", odt::test::Failures());
  return odt::test::Failures() == 0 ? 0 : 1;
}
