// SPDX-License-Identifier: BSD-3-Clause
// The Triangulator interface over TetGen: every failure is a status and a
// message, never a crash or an exception, and never a silently renumbered
// point set:
//  - a self-intersecting boundary (TetGen throws from terminatetetgen);
//  - a free point outside the domain (TetGen drops and renumbers it);
//  - a free point on a boundary face (TetGen's face recovery would fail and
//    Debian's TetGen 1.5 double-frees on that path: refused before it runs);
//  - two coincident free points;
//  - the normal case: positively oriented tets covering the domain;
//  - a TetGen assert() (Debian's libtet keeps them; some nearly degenerate
//    inputs fail one): abort() is turned into a failed call, the process
//    lives on, and TetGen works normally afterwards.
#include "odtEnergy.h"
#include "odtTestShapes.h"
#include "odtTriangulator.h"

#include <cstdio>
#include <cstdlib>

namespace odt
{
namespace detail
{
bool RunCatchingAbort(void (*function)(void*), void* data); // odtTetGenTerminate.cxx
}
}

using namespace odt;
using odt::test::Check;

int main()
{
  const SurfaceMesh cube = test::GridCube(2, -0.5, 0.5);
  const int nb = static_cast<int>(cube.points.size());
  TetGenTriangulator tetgen(cube.triangles, nb);

  std::vector<Vec3> points = cube.points;
  points.emplace_back(0.1, 0.05, -0.2);
  points.emplace_back(-0.2, 0.3, 0.1);
  TriangulationResult ok = tetgen.Triangulate(points);
  double volume = 0.0;
  bool positive = true;
  for (const Tetrahedron& t : ok.tets)
  {
    const double v = SignedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
    positive = positive && v > 0.0;
    volume += v;
  }
  Check(ok.status == TriangulationStatus::Ok && positive && std::abs(volume - 1.0) < 1e-12,
    "a valid configuration: positively oriented tets filling the cube");

  std::vector<Vec3> outside = points;
  outside.emplace_back(0.9, 0.0, 0.0);
  TriangulationResult r = tetgen.Triangulate(outside);
  std::printf("outside point: %s\n", r.message.c_str());
  Check(r.status == TriangulationStatus::PointRejected, "a point outside the domain is reported, not dropped");

  std::vector<Vec3> onFace = points;
  onFace.emplace_back(0.5, 0.1, 0.2); // on the face x = 0.5
  r = tetgen.Triangulate(onFace);
  std::printf("point on a boundary face: %s\n", r.message.c_str());
  Check(r.status == TriangulationStatus::PointRejected, "a point on a boundary face is refused before TetGen runs");

  std::vector<Vec3> twice = points;
  twice.push_back(points.back());
  r = tetgen.Triangulate(twice);
  std::printf("coincident points: %s\n", r.message.c_str());
  Check(r.status == TriangulationStatus::PointRejected, "coincident points are reported");

  // Two overlapping cubes as one PLC: TetGen throws; we get Failed.
  SurfaceMesh both = cube;
  for (const Vec3& p : cube.points)
  {
    both.points.push_back(p + Vec3(0.3, 0.2, 0.1));
  }
  for (const Triangle& t : cube.triangles)
  {
    both.triangles.push_back({ t[0] + nb, t[1] + nb, t[2] + nb });
  }
  TetGenTriangulator broken(both.triangles, static_cast<int>(both.points.size()));
  r = broken.Triangulate(both.points);
  std::printf("self-intersecting boundary: %s\n", r.message.c_str());
  Check(r.status == TriangulationStatus::Failed && !r.message.empty(),
    "a self-intersecting boundary gives Failed with TetGen's reason");

  r = tetgen.Triangulate(std::vector<Vec3>(cube.points.begin(), cube.points.begin() + 3));
  Check(r.status == TriangulationStatus::Failed, "fewer points than the boundary has is refused");

  // What a failed assertion inside TetGen does: abort().
  int calls = 0;
  const bool aborted = !detail::RunCatchingAbort([](void* n) { ++*static_cast<int*>(n); std::abort(); }, &calls);
  Check(aborted && calls == 1, "an abort() inside the guarded call is caught and the process lives on");
  const bool completed = detail::RunCatchingAbort([](void* n) { ++*static_cast<int*>(n); }, &calls);
  Check(completed && calls == 2, "a call that does not abort completes normally");
  r = tetgen.Triangulate(points);
  Check(r.status == TriangulationStatus::Ok && r.tets.size() == ok.tets.size(),
    "TetGen still works after a caught abort");
  return odt::test::Failures() == 0 ? 0 : 1;
}
