// SPDX-License-Identifier: BSD-3-Clause
// The incremental triangulator (odtIncrementalTriangulator.h) gives what
// TetGen builds from scratch from the same points:
//  - on random perturbations (from 1e-5 to 0.4 of the local spacing, as a
//    random walk) of points in the cube, the torus (with the Steiner points
//    of its first CDT absorbed as free points, as the driver does), the
//    L-shape and a graded cube: the same tets as TetGen, or, where the two
//    differ, a constrained Delaunay triangulation all the same (every
//    unconstrained face locally Delaunay by exact insphere, positive tets
//    filling the domain's volume, the boundary faces exactly the input
//    triangles), which is the same up to co-spherical ties;
//  - on a regular grid (every tet has co-spherical neighbours) moved and
//    moved back: a constrained Delaunay triangulation, ties aside;
//  - every path runs: certified skips, flips, stepwise relocation, region
//    re-triangulation (for inverted moves and for stuck faces), full rebuilds
//    (many inversions, failed local repair, changed point set), rejected
//    points (outside, on the boundary, coincident), and the mesh stays usable
//    after a rejection;
//  - a scan-like kept boundary (a bumpy sphere of 5120 triangles around a
//    few hundred points, where the constrained Delaunay triangulation often
//    does not exist without Steiner points): valid after every call, and no
//    full rebuild for a failed local repair (issue 30: on scans they
//    repeated until relocation was given up).
// Every call also runs the triangulator's own full check (validate option).
// The comparison is odtDelaunayCheck.h's.
#include "odtIncrementalTriangulator.h"
#include "odtDelaunayCheck.h"
#include "odtEnergy.h"
#include "odtRandom.h"
#include "odtTestShapes.h"
#include "odtTriangulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <string>

using namespace odt;
using odt::test::Check;

namespace
{

struct Shape
{
  std::string name;
  SurfaceMesh surface;
  std::function<bool(const Vec3&, double)> inside; ///< inside with a clearance
  std::function<double(const Vec3&)> density;      ///< relative sampling density
};

std::set<std::array<int, 4>> Sorted(const std::vector<Tetrahedron>& tets)
{
  std::set<std::array<int, 4>> s;
  for (Tetrahedron t : tets)
  {
    std::sort(t.begin(), t.end());
    s.insert(t);
  }
  return s;
}

struct Tally
{
  int calls = 0, identical = 0, ties = 0, tetgenNotCDT = 0, different = 0, statusMismatch = 0;
};

/// Compares the incremental result `a` with TetGen's `b` for the same points
/// (odtDelaunayCheck.h: identical, equal up to ties, or no less Delaunay
/// where TetGen's output is not constrained Delaunay).
void Compare(const TriangulationResult& a, const TriangulationResult& b, const std::vector<Vec3>& points,
  const SurfaceMesh& boundary, Tally& tally)
{
  ++tally.calls;
  if (a.status != b.status)
  {
    ++tally.statusMismatch;
    std::printf("  status differs: incremental %d (%s), TetGen %d (%s)\n", static_cast<int>(a.status),
      a.message.c_str(), static_cast<int>(b.status), b.message.c_str());
    return;
  }
  if (a.status != TriangulationStatus::Ok ||
    (a.steinerPoints.size() == b.steinerPoints.size() && Sorted(a.tets) == Sorted(b.tets)))
  {
    ++tally.identical;
    return;
  }
  // With Steiner points (TetGen added them in this call, both sides have
  // them): against TetGen's own result; else TetGen on the same points.
  std::vector<Vec3> all = points;
  all.insert(all.end(), a.steinerPoints.begin(), a.steinerPoints.end());
  const int nb = static_cast<int>(boundary.points.size());
  std::string why;
  const CDTAgreement agreement = a.steinerPoints.empty()
    ? CompareWithTetGen(all, a.tets, boundary.triangles, nb, &why)
    : (a.steinerPoints == b.steinerPoints ? CompareTriangulations(all, a.tets, b.tets, boundary.triangles, nb, &why)
                                          : CDTAgreement::Different);
  switch (agreement)
  {
    case CDTAgreement::Identical:
      ++tally.identical;
      break;
    case CDTAgreement::Ties:
      ++tally.ties;
      break;
    case CDTAgreement::NoLessDelaunay:
      ++tally.tetgenNotCDT;
      break;
    case CDTAgreement::Different:
      ++tally.different;
      std::printf("  different: %s\n", why.c_str());
      break;
  }
}

std::vector<Vec3> Sample(const Shape& shape, int count, double clearance, Random& random)
{
  std::vector<Vec3> samples;
  Vec3 lo = shape.surface.points.front(), hi = lo;
  for (const Vec3& p : shape.surface.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  while (static_cast<int>(samples.size()) < count)
  {
    const Vec3 p(random.Uniform(lo.x(), hi.x()), random.Uniform(lo.y(), hi.y()), random.Uniform(lo.z(), hi.z()));
    if (shape.inside(p, clearance) && random.Uniform() < shape.density(p))
    {
      samples.push_back(p);
    }
  }
  return samples;
}

/// Moves every free point along a random direction by `magnitude` × its
/// local spacing, unless that leaves the domain (with the clearance).
void Perturb(const Shape& shape, std::vector<Vec3>& points, int nb, double magnitude, double spacing,
  double clearance, Random& random)
{
  for (size_t i = nb; i < points.size(); ++i)
  {
    const double z = random.Uniform(-1.0, 1.0), phi = random.Uniform(0.0, 2.0 * M_PI);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Vec3 d(r * std::cos(phi), r * std::sin(phi), z);
    const double h = spacing / std::cbrt(shape.density(points[i]));
    const Vec3 q = points[i] + magnitude * h * random.Uniform() * d;
    if (shape.inside(q, clearance))
    {
      points[i] = q;
    }
  }
}

/// The random walk of one shape; returns the triangulator's statistics.
RelocationStatistics Walk(const Shape& shape, int count, const IncrementalTriangulatorOptions& options,
  const std::vector<double>& magnitudes, int rounds, Tally& tally, std::uint64_t seed)
{
  Random random(seed);
  const int nb = static_cast<int>(shape.surface.points.size());
  std::vector<Vec3> points = shape.surface.points;
  double extent = 0.0;
  for (const Vec3& p : points)
  {
    extent = std::max(extent, p.cwiseAbs().maxCoeff());
  }
  const double spacing = 2.0 * extent / std::cbrt(static_cast<double>(count + nb));
  const double clearance = 0.02 * spacing;
  const std::vector<Vec3> samples = Sample(shape, count, clearance, random);
  points.insert(points.end(), samples.begin(), samples.end());
  IncrementalTriangulatorOptions checked = options;
  checked.validate = true;
  IncrementalTriangulator inc(shape.surface.triangles, nb, checked);
  TetGenTriangulator tetgen(shape.surface.triangles, nb);
  TriangulationResult a = inc.Triangulate(points);
  TriangulationResult b = tetgen.Triangulate(points);
  Compare(a, b, points, shape.surface, tally);
  // Steiner points of the first CDT become free points, as in the driver.
  points.insert(points.end(), a.steinerPoints.begin(), a.steinerPoints.end());
  for (double m : magnitudes)
  {
    for (int r = 0; r < rounds; ++r)
    {
      Perturb(shape, points, nb, m, spacing, clearance, random);
      a = inc.Triangulate(points);
      b = tetgen.Triangulate(points);
      Compare(a, b, points, shape.surface, tally);
      if (a.status == TriangulationStatus::Ok && !a.steinerPoints.empty())
      {
        points.insert(points.end(), a.steinerPoints.begin(), a.steinerPoints.end());
      }
    }
  }
  return inc.GetStatistics();
}

void Print(const std::string& label, const RelocationStatistics& s, const Tally& t)
{
  std::printf("%s: %d calls, %d identical to TetGen, %d equal up to ties, %d where TetGen's is not a CDT (ours "
              "no less Delaunay), %d different, %d status mismatches\n",
    label.c_str(), t.calls, t.identical, t.ties, t.tetgenNotCDT, t.different, t.statusMismatch);
  std::printf("  moves %ld (certified %ld, tested %ld), flips 2-3 %ld 3-2 %ld 4-4 %ld, inverted %ld (stepwise "
              "%ld), regions %ld (failed %ld), stuck faces %ld (kept %ld), rejected %ld, rebuilds %ld (initial %ld, point "
              "set %ld, inversions %ld, failed repair %ld; by insertion %ld, by TetGen %ld)\n",
    s.movedVertices, s.certifiedMoves, s.checkedMoves, s.flips23, s.flips32, s.flips44, s.invertedVertices,
    s.stepwiseMoves, s.regionRepairs, s.regionFailures, s.stuckFaces, s.keptNonDelaunayFaces, s.pointsRejected, s.rebuilds,
    s.rebuildsInitial, s.rebuildsPointSet, s.rebuildsManyInversions, s.rebuildsFailedRepair, s.insertionBuilds,
    s.tetgenBuilds);
}

bool Same(const Tally& t)
{
  return t.calls > 0 && t.different == 0 && t.statusMismatch == 0;
}

} // namespace

int main()
{
  // The shapes in normalised coordinates (the core works in the unit box).
  const double pi = 3.14159265358979323846;
  Shape cube{ "cube", test::GridCube(6, -0.5, 0.5),
    [](const Vec3& p, double c) { return p.cwiseAbs().maxCoeff() < 0.5 - c; }, [](const Vec3&) { return 1.0; } };
  Shape torus{ "torus", test::Torus(0.5),
    [&](const Vec3& p, double c) {
      // Inside the inscribed polyhedron: the tube's and the ring's polygons.
      const double tube = 0.15 * std::cos(pi / 18.0) * std::cos(pi / 48.0) - c;
      const double rho = std::hypot(p.x(), p.y()) - 0.35;
      return rho * rho + p.z() * p.z() < tube * tube;
    },
    [](const Vec3&) { return 1.0; } };
  Shape lshape{ "L-shape", test::LShape(0.5),
    [](const Vec3& p, double c) {
      return std::abs(p.x()) < 0.5 - c && std::abs(p.y()) < 0.5 - c && std::abs(p.z()) < 0.25 - c &&
        !(p.x() > -c && p.y() > -c);
    },
    [](const Vec3&) { return 1.0; } };
  // Graded: density 30 times higher at a corner than at the opposite one.
  Shape graded{ "graded cube", test::GridCube(6, -0.5, 0.5), cube.inside,
    [](const Vec3& p) { return std::pow(1.0 / (1.0 + 1.2 * (p - Vec3(-0.5, -0.5, -0.5)).norm()), 3.0); } };

  // Reduced (the sanitizer tier): every walk with half the points and one
  // round per magnitude; the same comparisons and counters.
  const bool reduced = test::Reduced();
  const auto points = [reduced](int n) { return reduced ? n / 2 : n; };
  const auto rounds = [reduced](int r) { return reduced ? 1 : r; };
  if (reduced)
  {
    std::printf("reduced (ODT_TEST_REDUCED): every walk with half the points, 1 round per magnitude, 2 of 6 grid rounds\n");
  }
  const std::vector<double> magnitudes = { 1e-5, 1e-3, 1e-2, 0.05, 0.2, 0.4, 1e-3 };
  const IncrementalTriangulatorOptions defaults;
  RelocationStatistics total;
  std::uint64_t seed = 11;
  for (const Shape* shape : { &cube, &torus, &lshape, &graded })
  {
    Tally tally;
    const RelocationStatistics s = Walk(*shape, points(600), defaults, magnitudes, rounds(3), tally, seed++);
    Print(shape->name, s, tally);
    Check(Same(tally), (shape->name + ": every relocation gives TetGen's CDT (up to co-spherical ties)").c_str());
    total.certifiedMoves += s.certifiedMoves;
    total.flips23 += s.flips23;
    total.flips32 += s.flips32;
    total.stepwiseMoves += s.stepwiseMoves;
    total.insertionBuilds += s.insertionBuilds;
    if (shape == &torus)
    {
      Check(s.rebuildsPointSet == 0, "torus: absorbing the Steiner points as free points needs no rebuild");
    }
  }
  Check(total.certifiedMoves > 0, "small moves are skipped as certified");
  Check(total.flips23 > 0 && total.flips32 > 0, "moves are repaired by 2-3 and 3-2 flips");
  Check(total.stepwiseMoves > 0, "inverting moves are completed stepwise");
  Check(total.insertionBuilds > 0, "the mesh is built by inserting the points into the boundary's CDT");

  // Without certification, the same answers (the skip changes only the work).
  {
    IncrementalTriangulatorOptions o;
    o.certifiedSkip = false;
    Tally tally;
    const RelocationStatistics s = Walk(cube, points(600), o, magnitudes, rounds(2), tally, 5);
    Print("cube, no certified skip", s, tally);
    Check(Same(tally) && s.certifiedMoves == 0, "without the certified skip: the same CDTs, every move tested");
  }
  // TetGen's CDT of all the points instead of inserting them into the
  // boundary's.
  {
    IncrementalTriangulatorOptions o;
    o.ownInsertion = false;
    Tally tally;
    const RelocationStatistics s = Walk(graded, points(600), o, magnitudes, rounds(2), tally, 12);
    Print("graded cube, TetGen builds", s, tally);
    Check(Same(tally) && s.tetgenBuilds > 0 && s.insertionBuilds == 0,
      "with TetGen building the whole mesh: the same CDTs");
  }
  // Inverted moves by region re-triangulation (no stepwise relocation).
  {
    IncrementalTriangulatorOptions o;
    o.relocationSteps = 0;
    Tally tally;
    const RelocationStatistics s = Walk(lshape, points(600), o, { 0.2, 0.4 }, rounds(3), tally, 6);
    Print("L-shape, region re-triangulation", s, tally);
    Check(Same(tally) && s.regionRepairs > 0 && s.stepwiseMoves == 0,
      "inverted moves repaired by a local TetGen re-triangulation give TetGen's CDT");
  }
  // Stuck faces: with no flip budget every non-Delaunay face goes to the
  // region re-triangulation, and the flips on its boundary.
  {
    IncrementalTriangulatorOptions o;
    o.flipBudget = 0;
    Tally tally;
    const RelocationStatistics s = Walk(cube, points(300), o, { 1e-2, 0.05 }, rounds(2), tally, 7);
    Print("cube, no flip budget", s, tally);
    Check(Same(tally) && s.stuckFaces > 0 && s.regionRepairs > 0,
      "faces no flip may fix are re-triangulated locally, and the result is TetGen's CDT");
  }
  // Full rebuilds: no local repair at all, and too many inversions.
  {
    IncrementalTriangulatorOptions o;
    o.relocationSteps = 0;
    o.regionRepair = false;
    Tally tally;
    const RelocationStatistics s = Walk(torus, points(400), o, { 0.05, 0.4 }, rounds(2), tally, 8);
    Print("torus, no local repair", s, tally);
    Check(Same(tally) && s.rebuildsFailedRepair > 0, "when the local repair is off, TetGen rebuilds: the same CDT");
  }
  {
    IncrementalTriangulatorOptions o;
    o.rebuildFraction = 0.0;
    Tally tally;
    const RelocationStatistics s = Walk(graded, points(400), o, { 0.4 }, rounds(2), tally, 9);
    Print("graded, rebuild on any inversion", s, tally);
    Check(Same(tally) && s.rebuildsManyInversions > 0, "many inversions: a full rebuild, the same CDT");
  }

  // A scan's kept boundary: fine, curved and bumpy around a coarse interior
  // (the elephant at 8000 points). Many faces next to it are not Delaunay
  // and no flip removes them; they are kept (the triangulator's own check,
  // validate, runs after every call: no flippable non-Delaunay face, every
  // tet positive, the boundary kept), and rebuilds stay rare.
  {
    SurfaceMesh bumpy = test::Icosphere(4, 1.0);
    const auto radius = [](const Vec3& u) {
      return 0.4 * (1.0 + 0.35 * std::sin(7.0 * u.x()) * std::sin(7.0 * u.y()) * std::sin(7.0 * u.z()));
    };
    for (Vec3& p : bumpy.points)
    {
      p = radius(p.normalized()) * p.normalized();
    }
    Shape scan{ "bumpy sphere", bumpy,
      [&](const Vec3& p, double c) { return p.norm() < radius(p.normalized()) - 0.01 - c; },
      [](const Vec3&) { return 1.0; } };
    Random random(13);
    const int nb = static_cast<int>(bumpy.points.size());
    const double spacing = 0.8 / std::cbrt(static_cast<double>(points(600) + nb));
    const double clearance = 0.02 * spacing;
    std::vector<Vec3> all = bumpy.points;
    const std::vector<Vec3> samples = Sample(scan, points(600), clearance, random);
    all.insert(all.end(), samples.begin(), samples.end());
    IncrementalTriangulator inc(bumpy.triangles, nb);
    int calls = 0, valid = 0;
    for (double m : { 1e-2, 0.05, 0.2, 0.4, 0.2 })
    {
      for (int r = 0; r < rounds(8); ++r, ++calls)
      {
        Perturb(scan, all, nb, m, spacing, clearance, random);
        const TriangulationResult a = inc.Triangulate(all);
        if (a.status == TriangulationStatus::Ok)
        {
          TetMesh mesh;
          mesh.points = all;
          mesh.points.insert(mesh.points.end(), a.steinerPoints.begin(), a.steinerPoints.end());
          mesh.tets = a.tets;
          const test::MeshValidity v = test::CheckMesh(mesh, bumpy);
          valid += v.nonPositiveTets == 0 && v.boundaryMatches && v.missingInputVertices == 0;
        }
      }
    }
    const RelocationStatistics& s = inc.GetStatistics();
    std::printf("bumpy sphere (a scan's kept boundary): %d of %d calls valid; regions %ld (failed %ld), stuck faces "
                "%ld (kept %ld), rebuilds %ld (inversions %ld, failed repair %ld, given up %ld)\n",
      valid, calls, s.regionRepairs, s.regionFailures, s.stuckFaces, s.keptNonDelaunayFaces, s.rebuilds,
      s.rebuildsManyInversions, s.rebuildsFailedRepair, s.rebuildsFromScratch);
    Check(valid == calls && s.regionRepairs > 0 && s.keptNonDelaunayFaces > 0,
      "bumpy sphere: every call a valid mesh (positive tets, the boundary exactly the input), faces no flip "
      "removes re-triangulated or kept");
    Check(s.rebuildsFailedRepair == 0 && s.rebuildsFromScratch == 0,
      "bumpy sphere: no full rebuild for a failed local repair (there were 3 in 40 calls before issue 30)");
  }

  // A regular grid: every interior vertex has co-spherical neighbours.
  {
    const SurfaceMesh box = test::GridCube(6, -0.5, 0.5);
    const int nb = static_cast<int>(box.points.size());
    std::vector<Vec3> grid = box.points;
    for (int i = 1; i < 6; ++i)
      for (int j = 1; j < 6; ++j)
        for (int k = 1; k < 6; ++k)
          grid.emplace_back(-0.5 + i / 6.0, -0.5 + j / 6.0, -0.5 + k / 6.0);
    IncrementalTriangulatorOptions o;
    o.validate = true;
    IncrementalTriangulator inc(box.triangles, nb, o);
    TetGenTriangulator tetgen(box.triangles, nb);
    Tally tally;
    // Steiner points TetGen adds (the grid is degenerate) are taken over as
    // points, so both triangulators see the same point set.
    const auto run = [&](std::vector<Vec3>& p) {
      const TriangulationResult a = inc.Triangulate(p);
      Compare(a, tetgen.Triangulate(p), p, box, tally);
      return a.steinerPoints;
    };
    std::vector<Vec3> steiner = run(grid);
    grid.insert(grid.end(), steiner.begin(), steiner.end());
    Random random(3);
    std::vector<Vec3> moved = grid;
    for (int round = 0; round < (reduced ? 2 : 6); ++round)
    {
      // Move a third of the grid points by up to 0.3 spacing, then back.
      for (size_t i = nb; i < moved.size(); ++i)
      {
        if (random.Uniform() < 0.33)
        {
          moved[i] = grid[i] + Vec3(random.Uniform(-0.05, 0.05), random.Uniform(-0.05, 0.05),
                                 random.Uniform(-0.05, 0.05));
        }
      }
      steiner = run(moved);
      moved.insert(moved.end(), steiner.begin(), steiner.end());
      grid.insert(grid.end(), steiner.begin(), steiner.end());
      moved = grid;
      steiner = run(moved);
      grid.insert(grid.end(), steiner.begin(), steiner.end());
    }
    Print("regular grid", inc.GetStatistics(), tally);
    Check(Same(tally),
      "a regular grid moved and moved back: constrained Delaunay (but next to the boundary), as TetGen's, up to ties");
  }

  // Rejections leave a usable mesh; a changed point set rebuilds.
  {
    const SurfaceMesh box = test::GridCube(4, -0.5, 0.5);
    const int nb = static_cast<int>(box.points.size());
    Random random(4);
    std::vector<Vec3> points = box.points;
    for (int i = 0; i < 200; ++i)
    {
      points.emplace_back(random.Uniform(-0.45, 0.45), random.Uniform(-0.45, 0.45), random.Uniform(-0.45, 0.45));
    }
    IncrementalTriangulatorOptions o;
    o.validate = true;
    IncrementalTriangulator inc(box.triangles, nb, o);
    TetGenTriangulator tetgen(box.triangles, nb);
    Tally tally;
    Compare(inc.Triangulate(points), tetgen.Triangulate(points), points, box, tally);
    const auto rejected = [&](std::vector<Vec3> p, const char* what) {
      const TriangulationResult r = inc.Triangulate(p);
      std::printf("  %s: %s\n", what, r.message.c_str());
      Check(r.status == TriangulationStatus::PointRejected && tetgen.Triangulate(p).status == r.status, what);
    };
    std::vector<Vec3> p = points;
    p[nb + 5] = Vec3(0.9, 0.0, 0.0);
    rejected(p, "a point moved outside the domain is rejected, as by TetGen");
    p = points;
    p[nb + 6] = Vec3(0.5, 0.1, 0.2);
    rejected(p, "a point moved onto a boundary face is rejected");
    p = points;
    p[nb + 7] = points[nb + 8];
    rejected(p, "a point moved onto another point is rejected");
    p = points;
    p[nb + 9] = Vec3(0.9, 0.9, 0.9);
    p[nb + 10] += Vec3(0.01, 0.0, 0.0);
    rejected(p, "a move outside among other moves is rejected");
    std::vector<Vec3> next = points;
    Perturb(cube, next, nb, 0.3, 0.1, 0.002, random);
    Compare(inc.Triangulate(next), tetgen.Triangulate(next), next, box, tally);
    next.pop_back();
    Compare(inc.Triangulate(next), tetgen.Triangulate(next), next, box, tally);
    std::vector<Vec3> shifted = next;
    shifted[0] += Vec3(-0.01, 0.0, 0.0); // a boundary point moved: the boundary itself changed
    const TriangulationResult r = inc.Triangulate(shifted);
    Print("rejections and point-set changes", inc.GetStatistics(), tally);
    Check(Same(tally), "after rejections, relocations still give TetGen's CDT");
    Check(inc.GetStatistics().rebuildsPointSet == 2 && r.status == TriangulationStatus::Ok,
      "a removed point and a moved boundary point rebuild the mesh");
  }
  return odt::test::Failures() == 0 ? 0 : 1;
}
