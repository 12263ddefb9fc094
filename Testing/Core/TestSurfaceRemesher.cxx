// SPDX-License-Identifier: BSD-3-Clause
// The boundary remesher (Algorithm 1 step 1) on its own: sharp features kept
// exactly, shape kept, triangle quality, density following, and a valid
// (closed, manifold, oriented) output on a CAD-style bad input.
#include "odtGeometry.h"
#include "odtReferenceSurface.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceRemesher.h"
#include "odtSurfaceRepair.h"
#include "odtTestShapes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

using odt::test::Check;

namespace
{

/// Distance from p to the surface of the cube [-1, 1]^3.
double DistanceToCube(const odt::Vec3& p)
{
  const odt::Vec3 q = p.cwiseAbs();
  const double outside = (q - odt::Vec3::Ones()).cwiseMax(0.0).norm();
  if (outside > 0.0)
  {
    return outside;
  }
  return 1.0 - q.maxCoeff();
}

void Report(const char* name, const odt::SurfaceRemeshResult& r, double seconds)
{
  std::printf("%s: %zu vertices, %zu triangles, %d feature edges, %d curves, %d corners, %d iterations, %.2f s\n"
              "  before: min angle %.2f, mean min angle %.2f, %d below 30\n"
              "  after:  min angle %.2f, mean min angle %.2f, max angle %.2f, %d below 30\n",
    name, r.surface.points.size(), r.surface.triangles.size(), r.featureEdges, r.featureCurves, r.corners,
    r.iterations, seconds, r.before.minAngle, r.before.meanMinAngle, r.before.below30, r.after.minAngle,
    r.after.meanMinAngle, r.after.maxAngle, r.after.below30);
}

odt::SurfaceRemeshResult Remesh(const char* name, const odt::SurfaceMesh& input, const odt::DensityField& density,
  const odt::SurfaceRemeshParameters& parameters)
{
  const auto start = std::chrono::steady_clock::now();
  odt::SurfaceRemeshResult r = odt::RemeshSurface(input, density, parameters);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.error.empty())
  {
    std::printf("%s: error: %s\n", name, r.error.c_str());
  }
  Report(name, r, seconds);
  return r;
}

/// The output passes the same checks as the mesher's input, unchanged.
bool ValidSurface(const odt::SurfaceMesh& s)
{
  odt::SurfaceMesh copy = s;
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(copy);
  if (!report.ok)
  {
    std::printf("  surface check: %s\n", report.message.c_str());
  }
  return report.ok && report.reorientedTriangles == 0 && !report.flipped;
}

/**
 * The block [-1, 1]^3 with a slit of width `width` cut into it: the slab
 * |x| < width/2, y > -0.6 is removed, so two walls face each other `width`
 * apart over most of the block (a scan's crevice, much narrower than the
 * remesher's edge length). The boundary faces of a lattice of boxes, each
 * split in two triangles, outward oriented.
 */
odt::SurfaceMesh SlitBlock(double width)
{
  auto steps = [](std::vector<double> breaks, int per) {
    std::vector<double> c;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
    {
      const int n = breaks[i + 1] - breaks[i] < 0.1 ? 1 : per;
      for (int k = 0; k < n; ++k)
      {
        c.push_back(breaks[i] + (breaks[i + 1] - breaks[i]) * k / n);
      }
    }
    c.push_back(breaks.back());
    return c;
  };
  const std::array<std::vector<double>, 3> c = { steps({ -1.0, -0.5 * width, 0.5 * width, 1.0 }, 6),
    steps({ -1.0, -0.6, 1.0 }, 6), steps({ -1.0, 1.0 }, 10) };
  auto solid = [&](int i, int j, int k) {
    const int n[3] = { i, j, k };
    for (int a = 0; a < 3; ++a)
    {
      if (n[a] < 0 || n[a] + 1 >= static_cast<int>(c[a].size()))
      {
        return false;
      }
    }
    const double x = 0.5 * (c[0][i] + c[0][i + 1]), y = 0.5 * (c[1][j] + c[1][j + 1]);
    return !(std::abs(x) < 0.5 * width && y > -0.6);
  };
  odt::SurfaceMesh s;
  std::map<std::array<int, 3>, int> ids;
  auto id = [&](std::array<int, 3> n) {
    auto it = ids.find(n);
    if (it != ids.end())
    {
      return it->second;
    }
    s.points.emplace_back(c[0][n[0]], c[1][n[1]], c[2][n[2]]);
    return ids[n] = static_cast<int>(s.points.size()) - 1;
  };
  for (int i = 0; i + 1 < static_cast<int>(c[0].size()); ++i)
    for (int j = 0; j + 1 < static_cast<int>(c[1].size()); ++j)
      for (int k = 0; k + 1 < static_cast<int>(c[2].size()); ++k)
      {
        if (!solid(i, j, k))
        {
          continue;
        }
        for (int a = 0; a < 3; ++a)
        {
          for (int side = 0; side < 2; ++side)
          {
            std::array<int, 3> n = { i, j, k };
            n[a] += side ? 1 : -1;
            if (solid(n[0], n[1], n[2]))
            {
              continue;
            }
            // The face's corners in the order that faces +e_a, then reversed for -e_a.
            const int b = (a + 1) % 3, d = (a + 2) % 3;
            std::array<int, 3> p0 = { i, j, k };
            p0[a] += side;
            std::array<int, 3> p1 = p0, p2 = p0, p3 = p0;
            p1[b] += 1;
            p2[b] += 1;
            p2[d] += 1;
            p3[d] += 1;
            std::array<int, 4> q = { id(p0), id(p1), id(p2), id(p3) };
            if (!side)
            {
              std::swap(q[1], q[3]);
            }
            s.triangles.push_back({ q[0], q[1], q[2] });
            s.triangles.push_back({ q[0], q[2], q[3] });
          }
        }
      }
  return s;
}

/// Distance from p to the closest triangle of s.
double DistanceToSurface(const odt::Vec3& p, const odt::SurfaceMesh& s)
{
  double best = std::numeric_limits<double>::infinity();
  for (const odt::Triangle& t : s.triangles)
  {
    best = std::min(best, (odt::ClosestPointOnTriangle(p, s.points[t[0]], s.points[t[1]], s.points[t[2]]) - p).norm());
  }
  return best;
}

/**
 * The failure of the femur scan in a shape built here: a slit 25 times
 * narrower than the edge length, remeshed without features (as a scan is).
 * Triangles that follow the slit's walls down cut through each other; the
 * output must still be valid, on the input, and of the input's volume up
 * to the slit's.
 */
void TestNarrowSlit()
{
  const double width = 0.008;
  odt::SurfaceMesh input = SlitBlock(width);
  const odt::SurfaceReport inputReport = odt::CheckAndRepairSurface(input);
  Check(inputReport.ok, "slit block: the input is a valid surface");
  odt::UniformDensity uniform;
  odt::SurfaceRemeshParameters p;
  p.targetEdgeLength = 0.2;
  p.featureAngle = 180.0;
  const odt::SurfaceRemeshResult r = Remesh("slit block", input, uniform, p);
  Check(r.error.empty(), "slit block: remeshed without error");
  Check(ValidSurface(r.surface), "slit block: output closed, manifold, oriented, free of self-intersections");
  double worst = 0.0;
  for (const odt::Vec3& x : r.surface.points)
  {
    worst = std::max(worst, DistanceToSurface(x, input));
  }
  std::printf("  farthest vertex from the input %.3g, volume %.5f (input %.5f), %d repair collapses\n", worst,
    odt::SignedVolume(r.surface), inputReport.enclosedVolume, r.repairCollapses);
  Check(worst < 1e-9, "slit block: every output vertex on the input (within 1e-9)");
  // The repair's collapses leave thin triangles (down to its 1° floor); the
  // tidy-up raises them (measured: 6.9°).
  Check(r.after.minAngle >= 5.0, "slit block: smallest triangle angle at least 5 degrees after the tidy-up");
  // Without features the block's edges are cut about L/2 into each face
  // (L²/8 of section per unit length: 0.12 along its 24 edges, 1.5%), and
  // bridging the slit adds at most its volume (width x 1.6 x 2, 0.3%).
  Check(std::abs(odt::SignedVolume(r.surface) - inputReport.enclosedVolume) < 0.03 * inputReport.enclosedVolume,
    "slit block: enclosed volume within 3% of the input's");
}

/**
 * The repair on its own: a vertex of one slit wall pushed through the other
 * wall (what a remeshing step across a fold does) makes its triangles cross
 * that wall; the repair must leave a valid surface whose vertices are input
 * vertices.
 */
void TestRepairCrossing()
{
  const double width = 0.008;
  odt::SurfaceMesh s = SlitBlock(width);
  odt::CheckAndRepairSurface(s);
  int pushed = -1;
  for (int v = 0; v < static_cast<int>(s.points.size()) && pushed < 0; ++v)
  {
    const odt::Vec3& x = s.points[v];
    if (std::abs(x[0] + 0.5 * width) < 1e-12 && x[1] > -0.4 && x[1] < 0.8 && std::abs(x[2]) < 0.7)
    {
      pushed = v;
    }
  }
  Check(pushed >= 0, "repair: a vertex inside the slit wall x = -width/2");
  const odt::SurfaceMesh original = s;
  s.points[pushed][0] = 0.5 * width + 0.05;
  const odt::SurfaceDefects defects = odt::FindSurfaceDefects(s);
  std::printf("repair: %d crossing pairs before\n", defects.selfIntersections);
  Check(defects.selfIntersections > 0, "repair: the pushed vertex's triangles cross the other wall");
  std::vector<int> patch(s.triangles.size(), 0);
  const std::vector<char> removable(s.points.size(), 1);
  const odt::SurfaceRepairResult r = odt::RepairSurfaceDefects(s, patch, removable);
  std::printf("repair: %d operations in %d rounds, clean %d\n", r.collapses, r.rounds, int(r.clean));
  Check(r.clean && ValidSurface(s), "repair: the result is closed, manifold, oriented, free of self-intersections");
  Check(patch.size() == s.triangles.size(), "repair: the patch list follows the triangles");
  bool kept = r.keptVertices.size() == s.points.size();
  for (std::size_t v = 0; kept && v < s.points.size(); ++v)
  {
    kept = s.points[v] == (r.keptVertices[v] == pushed ? s.points[v] : original.points[r.keptVertices[v]]);
  }
  Check(kept, "repair: every vertex is an input vertex, unmoved");
}

/// Per vertex of odt::test::GridCube: RemovableVertex on a face, else (on
/// an edge or a corner of the cube) FixedVertex, as the remesher marks them.
std::vector<char> GridCubeFreedom(const odt::SurfaceMesh& s)
{
  std::vector<char> freedom;
  for (const odt::Vec3& x : s.points)
  {
    const bool face = (x.cwiseAbs().array() > 1.0 - 1e-12).count() == 1;
    freedom.push_back(face ? odt::RemovableVertex : odt::FixedVertex);
  }
  return freedom;
}

/**
 * The tidy-up on its own: a face vertex of a cube grid (right isosceles
 * triangles, 45°) pushed 90% of the way to a neighbour, as a repair
 * collapse leaves the triangles around a merged vertex, makes needles of
 * about 3°. Tidied around that vertex, with the projection onto the cube's
 * faces, the surface must stay valid and on the cube, and every angle must
 * be back above 25° (measured: 29.4° after the ten rounds).
 */
void TestTidyThinTriangles()
{
  const int n = 8;
  odt::SurfaceMesh s = odt::test::GridCube(n);
  auto faceOf = [](const odt::Vec3& x) {
    int axis = 0;
    x.cwiseAbs().maxCoeff(&axis);
    return 2 * axis + (x[axis] > 0.0);
  };
  std::vector<int> patch;
  for (const odt::Triangle& t : s.triangles)
  {
    patch.push_back(faceOf((s.points[t[0]] + s.points[t[1]] + s.points[t[2]]) / 3.0));
  }
  const std::vector<char> removable = GridCubeFreedom(s);
  std::vector<char> region(s.points.size(), 0);
  int pushed = -1, towards = -1;
  for (int v = 0; v < static_cast<int>(s.points.size()); ++v)
  {
    const odt::Vec3& x = s.points[v];
    pushed = (x - odt::Vec3(1, 0, 0)).norm() < 1e-12 ? v : pushed;
    towards = (x - odt::Vec3(1, 0.25, 0)).norm() < 1e-12 ? v : towards;
  }
  Check(pushed >= 0 && towards >= 0, "tidy: the grid has the vertices (1, 0, 0) and (1, 0.25, 0)");
  s.points[pushed] += 0.9 * (s.points[towards] - s.points[pushed]);
  region[pushed] = 1;
  const double before = odt::SummarizeTriangleAngles(s).minAngle;
  auto project = [](int face, const odt::Vec3& p, const odt::Vec3&) {
    odt::Vec3 q = p.cwiseMax(-1.0).cwiseMin(1.0);
    q[face / 2] = face % 2 ? 1.0 : -1.0;
    return q;
  };
  const odt::SurfaceTidyResult r =
    odt::TidyRepairedSurface(s, patch, removable, region, project, [](const odt::Vec3&) { return 2.0 / n; });
  const double after = odt::SummarizeTriangleAngles(s).minAngle;
  std::printf("tidy: min angle %.2f -> %.2f; %d flips, %d collapses, %d moves in %d rounds\n", before, after,
    r.flips, r.collapses, r.moves, r.rounds);
  Check(before < 10.0, "tidy: the pushed vertex makes triangles with an angle below 10 degrees");
  Check(ValidSurface(s), "tidy: the result is closed, manifold, oriented, free of self-intersections");
  Check(patch.size() == s.triangles.size(), "tidy: the patch list follows the triangles");
  double worst = 0.0;
  for (const odt::Vec3& x : s.points)
  {
    worst = std::max(worst, std::abs(DistanceToCube(x)));
  }
  Check(worst < 1e-12, "tidy: every vertex on the cube (within 1e-12)");
  Check(after >= 25.0, "tidy: every triangle angle at least 25 degrees (the grid's are 45)");
}

/// The tidy-up's projection onto the cube [-1, 1]^3: onto the face the
/// triangles' normal points to (the patch numbers are not used).
odt::Vec3 ProjectToCubeFace(int, const odt::Vec3& p, const odt::Vec3& normal)
{
  odt::Vec3 q = p.cwiseMax(-1.0).cwiseMin(1.0);
  int axis = 0;
  normal.cwiseAbs().maxCoeff(&axis);
  q[axis] = normal[axis] > 0.0 ? 1.0 : -1.0;
  return q;
}

/**
 * Pins far closer together than the size: on a cube grid, the feature
 * vertex (1, 1, 0.75) of an edge is pushed 90% of the way to the corner
 * (1, 1, 1), as a scan's crumpled crevice rim puts corners a tenth of the
 * size apart. Marked MergeablePin, the tidy-up must merge it into the corner
 * (which stays, exactly), leaving a valid surface on the cube whose smallest
 * angle rose above 20°; marked fixed, it must stay (the rule, not the rest
 * of the tidy-up, does it).
 */
void TestMergePins()
{
  const int n = 8;
  const odt::Vec3 corner(1, 1, 1), pin(1, 1, 0.975);
  for (bool mergeable : { true, false })
  {
    odt::SurfaceMesh s = odt::test::GridCube(n);
    std::vector<int> patch(s.triangles.size(), 0);
    std::vector<char> freedom = GridCubeFreedom(s);
    int pushed = -1;
    for (int v = 0; v < static_cast<int>(s.points.size()); ++v)
    {
      pushed = (s.points[v] - odt::Vec3(1, 1, 0.75)).norm() < 1e-12 ? v : pushed;
    }
    Check(pushed >= 0, "pins: the grid has the vertex (1, 1, 0.75)");
    s.points[pushed] = pin;
    freedom[pushed] = mergeable ? odt::MergeablePin : odt::FixedVertex;
    const double before = odt::SummarizeTriangleAngles(s).minAngle;
    // A size a little above the grid's spacing, so that merging the pin
    // (which lengthens the corner's edge to two spacings) is allowed.
    std::vector<char> everywhere(s.points.size(), 1);
    odt::TidyRepairedSurface(
      s, patch, freedom, everywhere, ProjectToCubeFace, [](const odt::Vec3&) { return 1.3 * 2.0 / n; });
    const double after = odt::SummarizeTriangleAngles(s).minAngle;
    int pins = 0, corners = 0;
    double worst = 0.0;
    for (const odt::Vec3& x : s.points)
    {
      pins += x == pin;
      corners += x == corner;
      worst = std::max(worst, std::abs(DistanceToCube(x)));
    }
    std::printf("pins (%s): min angle %.2f -> %.2f, pin %s\n", mergeable ? "mergeable" : "fixed", before, after,
      pins ? "kept" : "merged");
    Check(before < 5.0, "pins: the pushed vertex makes triangles with an angle below 5 degrees");
    Check(ValidSurface(s), "pins: the result is closed, manifold, oriented, free of self-intersections");
    Check(worst < 1e-12, "pins: every vertex on the cube (within 1e-12)");
    Check(corners == 1, "pins: the corner (1, 1, 1) is kept, exactly");
    if (mergeable)
    {
      Check(pins == 0, "pins: the mergeable pin is merged into the corner");
      Check(after > 20.0, "pins: every triangle angle above 20 degrees once the pin is merged");
    }
    else
    {
      Check(pins == 1, "pins: a fixed vertex is never merged away");
    }
  }
}

/**
 * A cluster of pins: the corner (1, 1, 1) of a cube grid and the feature
 * vertices next to it on its three edges, pushed 90% of the way to it (three
 * pins 0.025 from the corner, a tenth of the spacing, as on the femur's
 * crumpled crevice rims), all marked MergeablePin. No single collapse
 * between them leaves good triangles; the tidy-up must contract the cluster
 * into one vertex, the corner itself (the cluster's hub), and leave a valid
 * surface on the cube whose smallest angle rose above 20°.
 */
void TestContractPinCluster()
{
  const int n = 8;
  const odt::Vec3 corner(1, 1, 1);
  odt::SurfaceMesh s = odt::test::GridCube(n);
  std::vector<int> patch(s.triangles.size(), 0);
  std::vector<char> freedom = GridCubeFreedom(s);
  int pins = 0;
  for (int v = 0; v < static_cast<int>(s.points.size()); ++v)
  {
    odt::Vec3& x = s.points[v];
    for (int k = 0; k < 3; ++k)
    {
      odt::Vec3 next = corner;
      next[k] = 0.75;
      if ((x - next).norm() < 1e-12)
      {
        x[k] = 0.975;
        freedom[v] = odt::MergeablePin;
        ++pins;
      }
    }
    if (x == corner)
    {
      freedom[v] = odt::MergeablePin;
      ++pins;
    }
  }
  Check(pins == 4, "cluster: the corner and its three edge neighbours are pins");
  const double before = odt::SummarizeTriangleAngles(s).minAngle;
  std::vector<char> everywhere(s.points.size(), 1);
  const std::size_t verticesBefore = s.points.size();
  // A size twice the spacing: the contraction makes edges of 2.2 spacings.
  const odt::SurfaceTidyResult r = odt::TidyRepairedSurface(
    s, patch, freedom, everywhere, ProjectToCubeFace, [](const odt::Vec3&) { return 2.0 * 2.0 / n; });
  const double after = odt::SummarizeTriangleAngles(s).minAngle;
  int near = 0;
  double worst = 0.0;
  for (const odt::Vec3& x : s.points)
  {
    near += (x - corner).norm() < 0.03;
    worst = std::max(worst, std::abs(DistanceToCube(x)));
  }
  std::printf("cluster: min angle %.2f -> %.2f, %zu -> %zu vertices, %d collapses, %d flips, %d moves\n", before,
    after, verticesBefore, s.points.size(), r.collapses, r.flips, r.moves);
  Check(before < 5.0, "cluster: the pins make triangles with an angle below 5 degrees");
  Check(near == 1, "cluster: one vertex is left within 0.03 of the corner");
  Check(std::find(s.points.begin(), s.points.end(), corner) != s.points.end(),
    "cluster: it is the corner, exactly (the hub)");
  Check(ValidSurface(s), "cluster: the result is closed, manifold, oriented, free of self-intersections");
  Check(worst < 1e-12, "cluster: every vertex on the cube (within 1e-12)");
  Check(after > 20.0, "cluster: every triangle angle above 20 degrees");
}

/**
 * A scan's sharp chip, in a shape built here: on a cube of 12 triangles, the
 * top-face triangle (a, b, c) along the face's diagonal ab is split at a
 * point p sunk below the face, so the sliver (a, b, p) is tilted 72° and
 * ringed by feature edges, joined at the corners a and b to the cube's edge
 * network (so it is no short network). Its area, 0.045, is below
 * SmallestPatchFraction·L² at L = 2.5: with the merge its ring is dropped
 * and the cube's 12 edges, 8 corners and 6 faces are all that is left;
 * without it, the chip stays a patch of its own, with the curves ab and apb
 * (ab cutting the top face in two: 8 patches).
 */
void TestMergeSmallPatches()
{
  odt::SurfaceMesh chipped = odt::test::GridCube(1);
  bool split = false;
  for (std::size_t t = 0; t < chipped.triangles.size() && !split; ++t)
  {
    const odt::Triangle tri = chipped.triangles[t];
    for (int i = 0; i < 3 && !split; ++i)
    {
      const odt::Vec3 &a = chipped.points[tri[i]], &b = chipped.points[tri[(i + 1) % 3]],
                      &c = chipped.points[tri[(i + 2) % 3]];
      if (a.z() == 1.0 && b.z() == 1.0 && c.z() == 1.0 && a.x() != b.x() && a.y() != b.y())
      {
        const odt::Vec3 mid = 0.5 * (a + b);
        chipped.points.push_back(mid + 0.01 * (c - mid).normalized() + odt::Vec3(0.0, 0.0, -0.03));
        const int p = static_cast<int>(chipped.points.size()) - 1;
        chipped.triangles[t] = { tri[i], tri[(i + 1) % 3], p };
        chipped.triangles.push_back({ tri[(i + 1) % 3], tri[(i + 2) % 3], p });
        chipped.triangles.push_back({ tri[(i + 2) % 3], tri[i], p });
        split = true;
      }
    }
  }
  Check(split, "small patches: the chip is cut into the top face");
  const int chip = static_cast<int>(chipped.points.size()) - 1;
  const double edgeLength = 2.5;
  const odt::ReferenceSurface kept(chipped, 60.0, edgeLength, odt::NoiseTreatment::None);
  const odt::ReferenceSurface merged(chipped, 60.0, edgeLength, odt::NoiseTreatment::MergeSmallPatches);
  auto corners = [](const odt::ReferenceSurface& r) {
    return static_cast<int>(std::count(r.Kind.begin(), r.Kind.end(), odt::SurfaceVertexKind::Corner));
  };
  std::printf("small patches: without the merge %d patches, %zu curves, %d corners; with it %d patches, %zu "
              "curves, %d corners, %d feature edges dropped\n",
    kept.Patches, kept.CurveSegments.size(), corners(kept), merged.Patches, merged.CurveSegments.size(),
    corners(merged), merged.MergedPatchEdges);
  Check(kept.Patches == 8 && kept.CurveSegments.size() == 14,
    "small patches: without the merge, the chip stays and its edge ab cuts the top face in two");
  Check(merged.Patches == 6 && merged.MergedPatchEdges == 3, "small patches: merged, the cube's 6 faces are the patches");
  Check(merged.CurveSegments.size() == 12 && corners(merged) == 8,
    "small patches: merged, the cube's 12 edges and 8 corners are kept");
  Check(merged.Kind[chip] == odt::SurfaceVertexKind::Face, "small patches: the chip's tip lies on a face patch");
}

/// A box 1e6 × 1 × 1 (the fuzz corpus's stretched_1e6, as the pipeline's
/// normalised coordinates see it) at the size of 40 interior points: its
/// end caps are 1e-12 of L², small patches by area, but they end the four
/// long edges. Merged, they left those edges open and the pruning removed
/// every feature of the box; its remesh, a smooth tube, failed its check
/// after 20 s before the weakest treatment gave the box back (issue 29).
void TestMergeSmallPatchesKeepsLongFeatures()
{
  odt::SurfaceMesh box = odt::test::GridCube(1, 0.0, 1.0);
  for (odt::Vec3& x : box.points)
  {
    x = odt::Vec3(x.x(), 1e-6 * x.y(), 1e-6 * x.z());
  }
  const double edgeLength = 2.94e-5; // the first remesh's of the 40-point run
  auto corners = [](const odt::ReferenceSurface& r) {
    return static_cast<int>(std::count(r.Kind.begin(), r.Kind.end(), odt::SurfaceVertexKind::Corner));
  };
  for (const odt::NoiseTreatment noise : { odt::NoiseTreatment::MergeSmallPatches, odt::NoiseTreatment::FillCrowdedSpots })
  {
    const odt::ReferenceSurface r(box, 60.0, edgeLength, noise);
    std::printf("long box, noise treatment %d: %zu curves, %d corners, %d feature edges dropped, %d spots filled\n",
      static_cast<int>(noise), r.CurveSegments.size(), corners(r), r.MergedPatchEdges, r.FilledSpots);
    Check(r.CurveSegments.size() == 12 && corners(r) == 8 && r.MergedPatchEdges == 0 && r.FilledSpots == 0,
      "small patches: a long thin box's end caps end its long edges, and its 12 edges and 8 corners are kept");
  }
}

/// The unit sphere with a scan's crumpled spot: the vertices within
/// `outerRadius` of the north pole (and not within `innerRadius`: a ring) pushed in or
/// out by 0.03 (about the input's edge length, a quarter of the
/// remesher's), by a fixed pseudo-random sign, which folds the triangles
/// there by up to 120°.
odt::SurfaceMesh CrumpledSphere(double innerRadius = 0.0, double outerRadius = 0.3)
{
  odt::SurfaceMesh s = odt::test::Icosphere(5);
  for (std::size_t v = 0; v < s.points.size(); ++v)
  {
    odt::Vec3& x = s.points[v];
    const double d = (x - odt::Vec3(0.0, 0.0, 1.0)).norm();
    if (d < outerRadius && d >= innerRadius)
    {
      const unsigned hash = static_cast<unsigned>(v) * 2654435761u;
      x *= 1.0 + ((hash >> 16) & 1 ? 0.03 : -0.03);
    }
  }
  return s;
}

void TestFillCrowdedSpots()
{
  const odt::SurfaceMesh crumpled = CrumpledSphere();
  const double edgeLength = 0.12; // about what 1000 surface points give
  auto corners = [](const odt::ReferenceSurface& r) {
    return static_cast<int>(std::count(r.Kind.begin(), r.Kind.end(), odt::SurfaceVertexKind::Corner));
  };
  const odt::ReferenceSurface merged(crumpled, 60.0, edgeLength, odt::NoiseTreatment::MergeSmallPatches);
  const odt::ReferenceSurface filled(crumpled, 60.0, edgeLength, odt::NoiseTreatment::FillCrowdedSpots);
  std::printf("crowded spot: merged only %d corners, %zu curves; filled %d spot(s), %d corners, %zu curves, "
              "%zu -> %zu triangles\n",
    corners(merged), merged.CurveSegments.size(), filled.FilledSpots, corners(filled), filled.CurveSegments.size(),
    crumpled.triangles.size(), filled.Triangles.size());
  Check(corners(merged) >= odt::CrowdedCorners, "crowded spot: the crumple pins corners when only merged");
  Check(filled.FilledSpots == 1 && corners(filled) == 0 && filled.CurveSegments.empty(),
    "crowded spot: filled by one fan, which leaves no corner and no feature curve");
  odt::SurfaceMesh reference{ filled.Points, filled.Triangles };
  Check(ValidSurface(reference), "crowded spot: the filled reference is closed, manifold, oriented, uncrossed");

  odt::SurfaceRemeshParameters p;
  p.targetEdgeLength = edgeLength;
  odt::UniformDensity uniform;
  const odt::SurfaceRemeshResult r = Remesh("crowded spot", crumpled, uniform, p);
  double farthest = 0.0;
  for (const odt::Vec3& q : r.surface.points)
  {
    farthest = std::max(farthest, std::abs(q.norm() - 1.0));
  }
  std::printf("  filled spots %d; largest |‖x‖ - 1| %.3f\n", r.filledNoiseSpots, farthest);
  Check(r.error.empty() && r.filledNoiseSpots == 1, "crowded spot: remeshed with the spot filled");
  Check(ValidSurface(r.surface), "crowded spot: output closed, manifold, oriented, free of self-intersections");
  Check(r.corners == 0 && r.after.minAngle >= 25.0,
    "crowded spot: no corner is pinned and every triangle angle is at least 25 degrees");
  // The fan spans the spot's rim (radius about 0.3 + 1.5 L): it sinks below
  // the sphere by its sagitta, which stays below the edge length.
  Check(farthest < edgeLength, "crowded spot: every vertex within one edge length of the sphere");

  // A crumpled ring around a calm cap wider than the spot's reach: the spot
  // cuts the cap off, which would close into a bubble with its own fan (two
  // fans); it joins the spot instead.
  const odt::ReferenceSurface ring(
    CrumpledSphere(0.45, 0.65), 60.0, edgeLength, odt::NoiseTreatment::FillCrowdedSpots);
  odt::SurfaceMesh ringReference{ ring.Points, ring.Triangles };
  Check(ring.FilledSpots == 1 && ValidSurface(ringReference),
    "crowded spot: a ring's cut-off cap joins the spot (one fan, one closed outward component)");

  // A CAD part's sharp edges never crowd: a finely tessellated cube keeps
  // its 8 corners and 12 edges at the same size.
  const odt::SurfaceMesh cube = odt::test::GridCube(40);
  const odt::ReferenceSurface cad(cube, 60.0, edgeLength, odt::NoiseTreatment::FillCrowdedSpots);
  Check(cad.FilledSpots == 0 && corners(cad) == 8 && cad.CurveSegments.size() == 12,
    "crowded spot: a fine cube's corners and edges are not taken for noise");
}

void TestCube()
{
  // 12 triangles: the coarsest cube, nothing like the output's sizes.
  const odt::SurfaceMesh cube = odt::test::GridCube(1);
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = 1500;
  odt::UniformDensity uniform;
  const odt::SurfaceRemeshResult r = Remesh("cube", cube, uniform, p);
  Check(r.error.empty(), "cube: remeshed without error");
  Check(r.featureEdges == 12 && r.featureCurves == 12, "cube: 12 feature edges forming 12 curves");
  Check(r.corners == 8, "cube: 8 corners in the output");
  int cornersFound = 0;
  for (const odt::Vec3& c : cube.points)
  {
    for (const odt::Vec3& q : r.surface.points)
    {
      cornersFound += q == c; // exactly, not within a tolerance
    }
  }
  Check(cornersFound == 8, "cube: every corner is an output vertex, exactly");
  double worst = 0.0;
  for (const odt::Vec3& q : r.surface.points)
  {
    worst = std::max(worst, std::abs(DistanceToCube(q)));
  }
  std::printf("  largest distance of a vertex to the cube: %.3g\n", worst);
  Check(worst <= 1e-12, "cube: every output vertex within 1e-12 of the cube");
  // Edges are kept: the output edges lying on the 12 cube edges (two
  // coordinates at ±1) add up to 12 × 2.
  double featureLength = 0.0;
  for (const odt::Triangle& t : r.surface.triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      const odt::Vec3& a = r.surface.points[t[i]];
      const odt::Vec3& b = r.surface.points[t[(i + 1) % 3]];
      int onEdge = 0;
      for (int k = 0; k < 3; ++k)
      {
        onEdge += std::abs(a[k]) == 1.0 && b[k] == a[k];
      }
      if (onEdge >= 2)
      {
        featureLength += 0.5 * (a - b).norm(); // each edge is seen from its two triangles
      }
    }
  }
  std::printf("  length of output edges on the cube's edges: %.15g\n", featureLength);
  Check(std::abs(featureLength - 24.0) < 1e-9, "cube: the 12 edges are covered by output edges (total length 24)");
  const double volume = odt::SignedVolume(r.surface);
  std::printf("  enclosed volume %.15g\n", volume);
  Check(std::abs(volume - 8.0) < 1e-9, "cube: enclosed volume 8 (within 1e-9)");
  Check(ValidSurface(r.surface), "cube: output closed, manifold, oriented, free of self-intersections");
  const int n = static_cast<int>(r.surface.points.size());
  Check(std::abs(n - p.numberOfPoints) < 0.1 * p.numberOfPoints, "cube: vertex count within 10% of the request");
  // The 90° corners of the faces are split into two or three triangles, so
  // angles near 30° are forced there: the bound is lower than on smooth parts.
  Check(r.after.minAngle >= 25.0, "cube: minimum triangle angle >= 25 degrees");
  Check(r.after.meanMinAngle >= 48.0, "cube: mean smallest angle >= 48 degrees (near-equilateral)");
  // Reproducible: the jitter has a fixed seed and every pass a fixed order.
  const odt::SurfaceRemeshResult again = odt::RemeshSurface(cube, uniform, p);
  Check(again.surface.points == r.surface.points && again.surface.triangles == r.surface.triangles,
    "cube: a second run gives the identical surface");
}

void TestSphere()
{
  const odt::SurfaceMesh sphere = odt::test::Icosphere(5); // 10242 vertices, sagitta < 4e-4
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = 2000;
  odt::UniformDensity uniform;
  const odt::SurfaceRemeshResult r = Remesh("sphere", sphere, uniform, p);
  Check(r.error.empty(), "sphere: remeshed without error");
  Check(r.featureEdges == 0 && r.corners == 0, "sphere: no features");
  double worst = 0.0;
  for (const odt::Vec3& q : r.surface.points)
  {
    worst = std::max(worst, std::abs(q.norm() - 1.0));
  }
  std::printf("  largest |‖x‖ - 1|: %.3g\n", worst);
  Check(worst < 5e-4, "sphere: every vertex on the sphere within 5e-4 (the input's faceting)");
  Check(ValidSurface(r.surface), "sphere: output closed, manifold, oriented, free of self-intersections");
  Check(r.after.minAngle >= 30.0, "sphere: minimum triangle angle >= 30 degrees");
  Check(r.after.meanMinAngle >= 50.0, "sphere: mean smallest angle >= 50 degrees");
}

void TestCadCylinder()
{
  // Long thin side triangles (aspect ~20) and sliver fans on the caps.
  const odt::SurfaceMesh cylinder = odt::test::CadCylinder(64);
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = 1500;
  odt::UniformDensity uniform;
  const odt::SurfaceRemeshResult r = Remesh("cad cylinder", cylinder, uniform, p);
  Check(r.error.empty(), "cad cylinder: remeshed without error");
  Check(r.before.minAngle < 5.0, "cad cylinder: the input is bad (minimum angle below 5 degrees)");
  Check(r.featureCurves == 2, "cad cylinder: the two rims are the feature curves");
  Check(ValidSurface(r.surface), "cad cylinder: output closed, manifold, oriented, free of self-intersections");
  Check(r.after.minAngle >= 30.0, "cad cylinder: minimum triangle angle >= 30 degrees after remeshing");
  double worst = 0.0;
  for (const odt::Vec3& q : r.surface.points)
  {
    const double radial = std::hypot(q[0], q[1]);
    const double d = std::abs(q[2]) >= 1.0 - 1e-12 ? std::max(0.0, radial - 0.5) : std::abs(radial - 0.5);
    worst = std::max(worst, std::min(d, std::abs(std::abs(q[2]) - 1.0)));
  }
  // The input is a 64-gon prism: its faceting (sagitta 0.5(1 - cos(π/64)) = 6e-4) is the tolerance.
  Check(worst < 6.1e-4, "cad cylinder: vertices on the cylinder within its faceting");
}

void TestDensity()
{
  // ρ_s = exp(3x) on the sphere: edges should scale as ρ_s^(-1/4).
  const odt::SurfaceMesh sphere = odt::test::Icosphere(5);
  odt::FunctionDensity density([](const odt::Vec3& x) { return std::exp(3.0 * x[0]); }, std::exp(3.0));
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = 3000;
  const odt::SurfaceRemeshResult r = Remesh("graded sphere", sphere, density, p);
  Check(r.error.empty(), "graded sphere: remeshed without error");
  // Least-squares slope of log(edge length) against log(ρ at the midpoint).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const odt::Triangle& t : r.surface.triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      const odt::Vec3& a = r.surface.points[t[i]];
      const odt::Vec3& b = r.surface.points[t[(i + 1) % 3]];
      const double x = std::log(density.Evaluate(0.5 * (a + b)));
      const double y = std::log((a - b).norm());
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++n;
    }
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("  slope of log edge length against log density: %.4f (ideal -0.25)\n", slope);
  Check(std::abs(slope + 0.25) < 0.03, "graded sphere: edge length follows rho^(-1/4) (slope within 0.03)");
  Check(r.after.minAngle >= 25.0, "graded sphere: minimum triangle angle >= 25 degrees");
  Check(ValidSurface(r.surface), "graded sphere: output closed, manifold, oriented");
}

void TestParameters()
{
  odt::SurfaceRemeshParameters p;
  Check(p.check().empty(), "parameters: the defaults are valid");
  p.numberOfPoints = 3;
  Check(!p.check().empty(), "parameters: fewer than 4 points refused");
  p = {};
  p.featureAngle = 200;
  Check(!p.check().empty(), "parameters: a feature angle above 180 refused");
  p = {};
  p.targetEdgeLength = -1;
  Check(!p.check().empty(), "parameters: a negative target edge length refused");
  odt::UniformDensity uniform;
  p = {};
  p.iterations = 0;
  const odt::SurfaceRemeshResult r = odt::RemeshSurface(odt::test::GridCube(1), uniform, p);
  Check(!r.error.empty() && r.surface.triangles.empty(), "parameters: RemeshSurface refuses invalid parameters");
}

} // namespace

int main()
{
  TestParameters();
  TestCube();
  TestSphere();
  TestCadCylinder();
  TestDensity();
  TestNarrowSlit();
  TestRepairCrossing();
  TestTidyThinTriangles();
  TestMergePins();
  TestContractPinCluster();
  TestMergeSmallPatches();
  TestMergeSmallPatchesKeepsLongFeatures();
  TestFillCrowdedSpots();
  return odt::test::Failures() == 0 ? 0 : 1;
}
