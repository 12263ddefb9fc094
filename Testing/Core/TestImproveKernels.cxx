// SPDX-License-Identifier: BSD-3-Clause
// The kernels of the mesh-improvement stage on small configurations, each
// checked for what makes it usable: the improved cavity has a better worst
// quality (lexicographic), fills the same volume, keeps its boundary faces
// (IsValidReplacement, checked here against an independent volume sum and
// face comparison), and the programmes find the optimum (brute force).
//  - the exact predicates and the quality measures;
//  - edge removal (3-2, 4-4, 5-6, 6-8, 7-10): Klincsek's programme against
//    every triangulation of the ring;
//  - multi-face removal: the 2-3 flip and a two-face disc (4-4 inverse);
//  - smoothing: free, in a plane, along a line; the minimum-norm point;
//  - vertex insertion into a sliver; edge contraction of a short edge.
#include "odtCavity.h"
#include "odtEnergy.h"
#include "odtImproveQuality.h"
#include "odtPredicates.h"
#include "odtQuality.h"
#include "odtRandom.h"
#include "odtTestCheck.h"
#include "odtTopologicalMoves.h"
#include "odtVertexInsertion.h"
#include "odtVertexSmoothing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace odt;
using odt::test::Check;

namespace
{

double Volume(const std::vector<Vec3>& x, const std::vector<Tetrahedron>& tets)
{
  double v = 0.0;
  for (const Tetrahedron& t : tets)
  {
    v += SignedVolume(x[t[0]], x[t[1]], x[t[2]], x[t[3]]);
  }
  return v;
}

double Worst(const std::vector<Vec3>& x, const std::vector<Tetrahedron>& tets, const QualityMeasure& m)
{
  double w = 2.0;
  for (const Tetrahedron& t : tets)
  {
    w = std::min(w, m(x, t));
  }
  return w;
}

/// The boundary faces of a set of tetrahedra, oriented outward (a face
/// shared by two tetrahedra is met in both orders and cancels), each as
/// its canonical rotation, sorted: independent of odt::Tetrahedralization.
std::vector<std::array<int, 3>> BoundaryFaces(const std::vector<Tetrahedron>& tets)
{
  std::vector<std::array<int, 3>> faces;
  for (const Tetrahedron& t : tets)
  {
    for (const auto& f : OppositeFaces)
    {
      std::array<int, 3> face = { t[f[0]], t[f[1]], t[f[2]] };
      std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end());
  std::vector<std::array<int, 3>> boundary;
  for (const auto& f : faces)
  {
    const std::array<int, 3> reversed = { f[0], f[2], f[1] };
    if (!std::binary_search(faces.begin(), faces.end(), reversed))
    {
      boundary.push_back(f);
    }
  }
  return boundary;
}

/// Makes every tetrahedron positive (swaps two vertices of negative ones).
void Orient(const std::vector<Vec3>& x, std::vector<Tetrahedron>& tets)
{
  for (Tetrahedron& t : tets)
  {
    if (SignedVolume(x[t[0]], x[t[1]], x[t[2]], x[t[3]]) < 0.0)
    {
      std::swap(t[2], t[3]);
    }
  }
}

/// The checks every kernel result must pass, printed with the figures.
void CheckReplacement(const char* what, const std::vector<Vec3>& x, const std::vector<Tetrahedron>& before,
  const std::vector<Tetrahedron>& after, const QualityMeasure& m, int removedVertex = -1)
{
  const double v0 = Volume(x, before), v1 = Volume(x, after);
  const double w0 = Worst(x, before, m), w1 = Worst(x, after, m);
  std::printf("  %s: %zu -> %zu tets, worst quality %.4f -> %.4f, volume %.15f -> %.15f\n", what, before.size(),
    after.size(), w0, w1, v0, v1);
  std::string why;
  const bool valid = IsValidReplacement(x, before, after, removedVertex, &why);
  Check(valid, (std::string(what) + ": the replacement is valid (" + (valid ? "ok" : why) + ")").c_str());
  Check(QualityProfile::Of(x, after, m).Improves(QualityProfile::Of(x, before, m)),
    (std::string(what) + ": the worst quality improves (lexicographically)").c_str());
  Check(std::abs(v1 - v0) <= 1e-14 * std::abs(v0),
    (std::string(what) + ": the new tets fill the same volume (rel. 1e-14)").c_str());
  Check(BoundaryFaces(before) == BoundaryFaces(after),
    (std::string(what) + ": the cavity keeps its boundary faces").c_str());
}

void TestPredicates()
{
  std::printf("--- exact predicates\n");
  Random random(7);
  int agree = 0, trials = 1000;
  for (int i = 0; i < trials; ++i)
  {
    Vec3 p[4];
    for (Vec3& q : p)
    {
      q = Vec3(random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-1, 1));
    }
    const double v = SignedVolume(p[0], p[1], p[2], p[3]);
    agree += TetOrientation(p[0], p[1], p[2], p[3]) == (v > 0 ? 1 : -1);
  }
  std::printf("  orientation agrees with the signed volume on %d / %d random tets\n", agree, trials);
  Check(agree == trials, "TetOrientation is the sign of SignedVolume on random tetrahedra");
  Check(TetOrientation(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.25, 0.25, 0)) == 0,
    "four exactly coplanar points have orientation 0");
  const Vec3 t0(0, 0, 0), t1(1, 0, 0), t2(0, 1, 0), t3(0, 0, 1); // circumcentre (0.5, 0.5, 0.5)
  Check(InTetCircumsphere(t0, t1, t2, t3, Vec3(0.5, 0.5, 0.5)) == 1, "the circumcentre is inside the circumsphere");
  Check(InTetCircumsphere(t0, t1, t2, t3, Vec3(1, 1, 1)) == 0, "(1,1,1) is on the circumsphere of the corner tet");
  Check(InTetCircumsphere(t0, t1, t2, t3, Vec3(1, 1, 1.001)) == -1, "a point just beyond it is outside");
}

void TestQuality()
{
  std::printf("--- quality measures\n");
  const QualityMeasure sine = QualityMeasure::MinimumSine();
  const Vec3 r0(1, 1, 1), r1(1, -1, -1), r2(-1, 1, -1), r3(-1, -1, 1); // regular
  const double regular = sine(r0, r1, r3, r2) > 0 ? sine(r0, r1, r3, r2) : sine(r0, r1, r2, r3);
  std::printf("  regular tetrahedron: %.6f (sin 70.53° = %.6f)\n", regular, std::sqrt(8.0) / 3.0);
  Check(std::abs(regular - std::sqrt(8.0) / 3.0) < 1e-12, "the regular tetrahedron has quality sin(acos(1/3))");
  Random random(3);
  double worstError = 0.0;
  const QualityMeasure biased = QualityMeasure::ForTargets(30.0, 135.0);
  int biasedAgrees = 0;
  for (int i = 0; i < 2000; ++i)
  {
    Vec3 p[4];
    for (Vec3& q : p)
    {
      q = Vec3(random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-1, 1));
    }
    if (SignedVolume(p[0], p[1], p[2], p[3]) < 0)
    {
      std::swap(p[2], p[3]);
    }
    const TetQuality q = ComputeTetQuality(p[0], p[1], p[2], p[3]);
    // sin is unimodal on [0°, 180°]: the smallest sine is at an extreme angle.
    const double expected =
      std::min(std::sin(q.minDihedral * M_PI / 180.0), std::sin(q.maxDihedral * M_PI / 180.0));
    worstError = std::max(worstError, std::abs(sine(p[0], p[1], p[2], p[3]) - expected));
    const bool inRange = q.minDihedral >= 30.0 && q.maxDihedral <= 135.0;
    biasedAgrees += inRange == (biased(p[0], p[1], p[2], p[3]) >= QualityThreshold(30.0));
  }
  std::printf("  minimum sine vs sin of the extreme dihedral angles: max error %.2e\n", worstError);
  Check(worstError < 1e-9, "the minimum sine is the smallest sine of the dihedral angles (1e-9)");
  std::printf("  biased factor %.4f; in-range test agrees on %d / 2000 random tets\n", biased.obtuseFactor,
    biasedAgrees);
  Check(std::abs(biased.obtuseFactor - std::sin(M_PI / 6) / std::sin(M_PI / 4)) < 1e-15,
    "the biased factor for [30°, 135°] is sin 30° / sin 45°");
  Check(biasedAgrees == 2000, "biased quality ≥ sin 30° exactly when every dihedral angle is in [30°, 135°]");
  Check(sine(r0, r1, r2, r3) * sine(r0, r1, r3, r2) < 0, "an inverted tetrahedron has negative quality");
  const QualityProfile a(std::vector<double>{ 0.2, 0.5, 0.6 }), b(std::vector<double>{ 0.5, 0.2, 0.7 }),
    c(std::vector<double>{ 0.21, 0.3 });
  Check(!a.Improves(b) && b.Improves(a),
    "profiles compare lexicographically from the worst (0.2 0.5 0.6 < 0.2 0.5 0.7)");
  Check(c.Improves(a) && !a.Improves(c), "a better worst wins whatever follows");
  Check(!a.Improves(a), "a profile does not improve on itself");
}

/// Enumerates the triangulations of the convex polygon 0..m−1 recursively.
std::vector<std::vector<std::array<int, 3>>> Triangulations(int i, int k)
{
  if (k - i < 2)
  {
    return { {} };
  }
  std::vector<std::vector<std::array<int, 3>>> all;
  for (int j = i + 1; j < k; ++j)
  {
    for (const auto& left : Triangulations(i, j))
    {
      for (const auto& right : Triangulations(j, k))
      {
        std::vector<std::array<int, 3>> t = left;
        t.insert(t.end(), right.begin(), right.end());
        t.push_back({ i, j, k });
        all.push_back(t);
      }
    }
  }
  return all;
}

void TestEdgeRemoval()
{
  std::printf("--- edge removal\n");
  const QualityMeasure m = QualityMeasure::MinimumSine();
  Random random(11);
  for (int ring = 3; ring <= 7; ++ring)
  {
    // A ring around a vertical edge whose last vertex sits 6° from the one
    // before it and closer to the axis: the tet between them is a sliver
    // around the edge (a dihedral angle of ~6° at ab). The 3-ring is the
    // classic 3-2 case: three tets around an edge through a triangle. Small
    // perturbations, so that no two triangulations tie.
    std::vector<Vec3> x;
    const double height = ring == 3 ? 0.82 : 1.0;
    x.emplace_back(0.02, -0.01, height);  // a
    x.emplace_back(-0.01, 0.03, -height); // b
    std::vector<int> r;
    for (int i = 0; i < ring; ++i)
    {
      // Clockwise seen from a (above).
      double angle = -2.0 * M_PI * i / (ring == 3 ? ring : ring - 1) + random.Uniform(-0.02, 0.02);
      double radius = 1.0;
      if (ring > 3 && i == ring - 1)
      {
        angle = -2.0 * M_PI * (ring - 2) / (ring - 1) - 0.1;
        radius = 0.4;
      }
      x.emplace_back(radius * std::cos(angle), radius * std::sin(angle), random.Uniform(-0.03, 0.03));
      r.push_back(2 + i);
    }
    std::vector<Tetrahedron> before;
    for (int i = 0; i < ring; ++i)
    {
      before.push_back({ 0, 1, r[i], r[(i + 1) % ring] });
    }
    Check(Worst(x, before, m) > 0, "the ring's tetrahedra are positive as given");
    const CavityReplacement best = BestEdgeRemoval(x, 0, 1, r, m);
    Check(best.found && static_cast<int>(best.added.size()) == 2 * (ring - 2),
      ("edge removal of a " + std::to_string(ring) + "-ring makes 2(m-2) tets").c_str());
    // Brute force over all triangulations of the ring.
    double bruteBest = -2.0;
    for (const auto& tri : Triangulations(0, ring - 1))
    {
      double w = 2.0;
      for (const auto& t : tri)
      {
        w = std::min({ w, m(x[r[t[0]]], x[r[t[1]]], x[r[t[2]]], x[1]), m(x[r[t[2]]], x[r[t[1]]], x[r[t[0]]], x[0]) });
      }
      bruteBest = std::max(bruteBest, w);
    }
    std::printf("  %d-ring: %zu triangulations, programme %.6f, brute force %.6f\n", ring,
      Triangulations(0, ring - 1).size(), best.worst, bruteBest);
    Check(std::abs(best.worst - bruteBest) < 1e-15 && std::abs(best.worst - Worst(x, best.added, m)) < 1e-15,
      "Klincsek's programme finds the best triangulation of the ring");
    const std::string name = std::to_string(ring) + "-" + std::to_string(2 * (ring - 2)) + " flip";
    CheckReplacement(name.c_str(), x, before, best.added, m);
  }
}

void TestMultiFaceRemoval()
{
  std::printf("--- multi-face removal\n");
  const QualityMeasure m = QualityMeasure::MinimumSine();
  {
    // 2-3: two flat tets on a big triangle; three around the new edge ab.
    std::vector<Vec3> x = { { 0.01, 0.02, 0.15 }, { -0.02, 0.01, -0.15 }, { 1, 0, 0 }, { -0.5, 0.866, 0.01 },
      { -0.5, -0.866, -0.01 } };
    std::vector<Tetrahedron> before = { { 2, 3, 4, 0 }, { 2, 3, 4, 1 } };
    Orient(x, before);
    const CavityReplacement r = BestMultiFaceRemoval(x, 0, 1, { 2, 3, 4 }, before, before, m);
    Check(r.found && r.added.size() == 3 && r.removed.size() == 2, "the 2-3 flip: 2 tets removed, 3 made");
    CheckReplacement("2-3 flip", x, before, r.added, m);
  }
  {
    // Two sandwiched faces (a quad split by its diagonal 2-4) between a
    // and b, close to its plane: 4 flat tets become 4 around the edge ab.
    std::vector<Vec3> x = { { 0.02, 0.01, 0.2 }, { -0.01, -0.02, -0.2 }, { 1, 0, 0.01 }, { 0, 1, -0.01 },
      { -1, 0, 0.02 }, { 0, -1, 0 } };
    std::vector<Tetrahedron> before = { { 2, 3, 4, 0 }, { 2, 3, 4, 1 }, { 2, 4, 5, 0 }, { 2, 4, 5, 1 } };
    Orient(x, before);
    const CavityReplacement r = BestMultiFaceRemoval(x, 0, 1, { 2, 3, 4 }, before, before, m);
    std::printf("  two-face disc: %zu faces taken\n", r.removed.size() / 2);
    Check(r.found && r.removed.size() == 4 && r.added.size() == 4,
      "the best set takes both faces: 4 tets removed, 4 made around ab");
    CheckReplacement("two-face removal", x, before, r.added, m);
  }
  {
    // A disc of 5 faces around an interior vertex c: taking all would lose c.
    std::vector<Vec3> x = { { 0, 0, 0.3 }, { 0, 0, -0.3 }, { 0.01, -0.02, 0.0 } };
    for (int i = 0; i < 5; ++i)
    {
      const double angle = 2.0 * M_PI * i / 5;
      x.emplace_back(std::cos(angle), std::sin(angle), 0.0);
    }
    std::vector<Tetrahedron> before;
    for (int i = 0; i < 5; ++i)
    {
      before.push_back({ 2, 3 + i, 3 + (i + 1) % 5, 0 });
      before.push_back({ 2, 3 + i, 3 + (i + 1) % 5, 1 });
    }
    Orient(x, before);
    const CavityReplacement r = BestMultiFaceRemoval(x, 0, 1, { 2, 3, 4 }, before, before, m);
    std::string why;
    const bool valid = r.found && IsValidReplacement(x, r.removed, r.added, -1, &why);
    std::printf("  disc around a vertex: %zu of 5 faces taken, %s\n", r.removed.size() / 2,
      valid ? "valid" : why.c_str());
    Check(valid && r.removed.size() < 10, "the programme's choice is valid and keeps the centre vertex");
    // Taking all five faces: the edge ab with the pentagon as its ring. Its
    // boundary is the cavity's, but the centre vertex would be lost.
    std::vector<Tetrahedron> all;
    for (int i = 0; i < 5; ++i)
    {
      all.push_back({ 0, 1, 3 + i, 3 + (i + 1) % 5 });
    }
    Orient(x, all);
    why.clear();
    const bool refused = !IsValidReplacement(x, before, all, -1, &why);
    Check(refused && why.find("lost") != std::string::npos,
      ("removing every face around a vertex is refused (" + why + ")").c_str());
    Check(IsValidReplacement(x, before, all, 2), "(the same with that vertex declared removed passes)");
    // An inverted tetrahedron and a replacement that overlaps are refused too.
    std::vector<Tetrahedron> inverted = before;
    std::swap(inverted[0][0], inverted[0][1]);
    Check(!IsValidReplacement(x, before, inverted), "a replacement with an inverted tetrahedron is refused");
    std::vector<Tetrahedron> doubled = before;
    doubled.push_back(before[0]);
    Check(!IsValidReplacement(x, before, doubled), "a replacement that covers a tetrahedron twice is refused");
  }
}

void TestSmoothing()
{
  std::printf("--- smoothing\n");
  {
    Check((MinimumNormPoint({ Vec3(1, 0, 0), Vec3(0, 1, 0) }) - Vec3(0.5, 0.5, 0)).norm() < 1e-15,
      "minimum-norm point of two vectors: the midpoint of their segment");
    Check(MinimumNormPoint({ Vec3(1, 0, 0), Vec3(-1, 0.1, 0), Vec3(0, -1, 0) }).norm() < 1e-15,
      "minimum-norm point is 0 when the origin is in the hull");
    Check((MinimumNormPoint({ Vec3(1, 1, 0), Vec3(1, -1, 0), Vec3(1, 0, 1), Vec3(3, 0, 0) }) - Vec3(1, 0, 0)).norm() <
        1e-15,
      "minimum-norm point on an edge of the hull");
  }
  const QualityMeasure m = QualityMeasure::MinimumSine();
  // An interior vertex of an icosahedron, pushed towards one face.
  std::vector<Vec3> x;
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  const double v[12][3] = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 }, { 0, -1, g }, { 0, 1, g },
    { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 }, { -g, 0, -1 }, { -g, 0, 1 } };
  for (const auto& p : v)
  {
    x.push_back(Vec3(p[0], p[1], p[2]).normalized());
  }
  const int faces[20][3] = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 },
    { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  const Vec3 towards = (x[0] + x[11] + x[5]) / 3.0;
  x.push_back(0.7 * towards); // vertex 12
  std::vector<Tetrahedron> star;
  for (const auto& f : faces)
  {
    star.push_back({ f[0], f[1], f[2], 12 });
  }
  Orient(x, star);
  const double before = Worst(x, star, m);
  const SmoothingResult r = SmoothVertex(x, 12, star, m);
  std::printf("  free vertex: worst %.4f -> %.4f in %d iterations, distance to the centre %.2e -> %.2e\n",
    r.before, r.worst, r.iterations, x[12].norm(), r.position.norm());
  Check(r.improved && r.worst > before + 0.1, "smoothing raises the star's worst quality");
  std::vector<Vec3> moved = x;
  moved[12] = r.position;
  Check(std::abs(r.worst - Worst(moved, star, m)) < 1e-15 && Worst(moved, star, m) > 0,
    "the reported quality is that of the new position, every tet positive");
  Check(r.position.norm() < 0.05, "the optimum of the regular star is (near) its centre");

  // A boundary vertex on the plane z = 0 of a square pyramid fan, pushed
  // sideways: it slides back in the plane and stays in it.
  std::vector<Vec3> y = { { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0.55, 0.3, 0 } };
  std::vector<Tetrahedron> fan;
  for (int i = 0; i < 4; ++i)
  {
    fan.push_back({ i, (i + 1) % 4, 4, 5 });
  }
  Orient(y, fan);
  MotionConstraint plane;
  plane.kind = MotionConstraint::InPlane;
  plane.origin = y[5];
  plane.axis = Vec3(0, 0, 1);
  const SmoothingResult p = SmoothVertex(y, 5, fan, m, plane);
  std::printf("  in-plane vertex: worst %.4f -> %.4f, position (%.4f, %.4f, %.1e)\n", p.before, p.worst,
    p.position.x(), p.position.y(), p.position.z());
  Check(p.improved && p.position.z() == 0.0, "sliding in the plane improves and keeps z = 0 exactly");
  // The same on the line y = 0, z = 0.
  MotionConstraint line;
  line.kind = MotionConstraint::OnLine;
  line.origin = Vec3(0.55, 0.0, 0.0);
  line.axis = Vec3(1, 0, 0);
  y[5] = line.origin;
  const SmoothingResult l = SmoothVertex(y, 5, fan, m, line);
  std::printf("  on-line vertex: worst %.4f -> %.4f, position (%.4f, %.1e, %.1e)\n", l.before, l.worst,
    l.position.x(), l.position.y(), l.position.z());
  Check(l.improved && l.position.y() == 0.0 && l.position.z() == 0.0, "sliding on the line improves and stays on it");
  MotionConstraint fixed;
  fixed.kind = MotionConstraint::Fixed;
  Check(!SmoothVertex(y, 5, fan, m, fixed).improved, "a fixed vertex does not move");
}

void TestInsertionAndContraction()
{
  std::printf("--- vertex insertion\n");
  const QualityMeasure m = QualityMeasure::MinimumSine();
  {
    // A flat sliver (a near-square, its diagonals 0.1 apart in z) between a
    // top and a bottom apex: 5 tets of an octahedron.
    std::vector<Vec3> x = { { 1, 0, 0.05 }, { -1, 0, 0.05 }, { 0, 1, -0.05 }, { 0, -1, -0.05 }, { 0, 0, 1 },
      { 0, 0, -1 } };
    std::vector<Tetrahedron> tets = { { 0, 1, 2, 3 }, { 0, 1, 2, 4 }, { 0, 1, 3, 4 }, { 2, 3, 0, 5 },
      { 2, 3, 1, 5 } };
    Orient(x, tets);
    const VertexChange r = BestInsertion(x, tets, 0, 6, m);
    Check(r.found, "an insertion is found");
    std::vector<Vec3> with = x;
    with.push_back(r.position);
    std::printf("  new vertex at (%.3f, %.3f, %.3f), %zu of %zu tets in the cavity\n", r.position.x(),
      r.position.y(), r.position.z(), r.removed.size(), tets.size());
    std::vector<Tetrahedron> untouched;
    for (const Tetrahedron& t : tets)
    {
      if (std::find(r.removed.begin(), r.removed.end(), t) == r.removed.end())
      {
        untouched.push_back(t);
      }
    }
    std::vector<Tetrahedron> after = untouched;
    after.insert(after.end(), r.added.begin(), r.added.end());
    CheckReplacement("insertion into a sliver", with, tets, after, m);
  }
  std::printf("--- edge contraction\n");
  {
    // The centre of an octahedron split into two vertices 0.02 apart: the
    // tets around the short edge are needles and slivers.
    std::vector<Vec3> x = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 },
      { 0.01, 0.003, 0.002 }, { -0.01, -0.002, 0.001 } };
    // A triangulation: the octahedron's 8 faces joined to u (6) or v (7),
    // plus the tets on the short edge uv, split by the plane x = 0.
    std::vector<Tetrahedron> tets;
    const int faces[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 },
      { 3, 1, 5 }, { 0, 3, 5 } };
    for (const auto& f : faces)
    {
      const bool positiveX = f[0] == 0 || f[1] == 0;
      tets.push_back({ f[0], f[1], f[2], positiveX ? 6 : 7 });
    }
    // Faces on the plane x = 0 between the halves: (2,4), (4,3), (3,5), (5,2)
    // with u and v.
    const int between[4][2] = { { 2, 4 }, { 4, 3 }, { 3, 5 }, { 5, 2 } };
    for (const auto& e : between)
    {
      tets.push_back({ e[0], e[1], 6, 7 });
    }
    Orient(x, tets);
    std::string why;
    Check(IsValidReplacement(x, {}, {}, -1, &why), "(empty replacement is trivially valid)");
    const double total = Volume(x, tets);
    std::printf("  octahedron volume %.15f (4/3 expected), worst quality %.4f\n", total, Worst(x, tets, m));
    MotionConstraint free;
    const VertexChange r = BestContraction(x, 6, 7, tets, free, m);
    Check(r.found && r.added.size() == 8, "contracting the short edge leaves the 8 tets of the centre");
    std::vector<Vec3> moved = x;
    moved[6] = r.position;
    CheckReplacement("contraction", moved, tets, r.added, m, 7);
    MotionConstraint fixed;
    fixed.kind = MotionConstraint::Fixed;
    fixed.origin = x[6];
    const VertexChange f = BestContraction(x, 6, 7, tets, fixed, m);
    Check(f.found && f.position == x[6], "a vertex that may not move keeps its position");
  }
}

} // namespace

int main()
{
  TestPredicates();
  TestQuality();
  TestEdgeRemoval();
  TestMultiFaceRemoval();
  TestSmoothing();
  TestInsertionAndContraction();
  std::printf("%d failure(s)\n", odt::test::Failures());
  return odt::test::Failures() == 0 ? 0 : 1;
}
