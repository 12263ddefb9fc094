// SPDX-License-Identifier: BSD-3-Clause
// The TetGen guard (odtTetGenCall.h): every TetGen call runs in a child
// process, so
//  - a call that crashes (a segmentation fault inside tetrahedralize) is a
//    failed call with a message, and the host process lives on;
//  - a call past its time limit is stopped within a fraction of a second of
//    it, and one whose keepGoing says stop is stopped as well;
//  - crashing calls do not leak into the host: 30 of them grow its resident
//    memory by less than 20 MB (an in-process abort leaked 3.4 MB each);
//  - the isolated call returns exactly what the in-process call returns
//    (points and tetrahedra, bit for bit);
//  - a worker process (many calls, one fork) gives the same tetrahedra as a
//    child per call, starts once for 50 calls, and after a call past its
//    time limit is killed and started again, the next call's result right;
//  - the triangulator meshes a Schönhardt prism with interior points, on
//    which TetGen crashed the host before (a segfault in the evaluation's
//    Steiner point suppression), or reports why not.
#include "odtTestShapes.h"
#include "odtRandom.h"
#include "odtTetGenCall.h"
#include "odtTriangulator.h"

#define TETLIBRARY
#include <tetgen.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace odt;
using odt::test::Check;

namespace
{

double ResidentMegabytes()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// A deterministic crash: TetGen reads a point list that is not there.
std::string CrashingCall(TetGenOutcome& outcome)
{
  tetgenio in, out;
  in.numberofpoints = 1000;
  in.pointlist = nullptr;
  return detail::CallTetGen("Q", in, out, {}, &outcome);
}

std::vector<Vec3> RandomPoints(int n, std::uint64_t seed)
{
  Random random(seed);
  std::vector<Vec3> points(n);
  for (Vec3& p : points)
  {
    p = Vec3(random.Uniform(), random.Uniform(), random.Uniform());
  }
  return points;
}

} // namespace

int main()
{
  // --- A crash inside TetGen ------------------------------------------------
  {
    TetGenOutcome outcome = TetGenOutcome::Ok;
    const std::string message = CrashingCall(outcome);
    std::printf("crashing call: %s\n", message.c_str());
    Check(outcome == TetGenOutcome::Crashed && message.find("crashed") != std::string::npos,
      "a segmentation fault inside TetGen is a failed call with a message; the host lives on");
  }
  // --- Time limit and keepGoing ---------------------------------------------
  {
    const std::vector<Vec3> points = RandomPoints(300000, 1);
    tetgenio in, out;
    detail::SetTetGenPoints(in, points);
    TetGenCallLimits limits;
    limits.seconds = 0.05;
    TetGenOutcome outcome = TetGenOutcome::Ok;
    const auto start = std::chrono::steady_clock::now();
    const std::string message = detail::CallTetGen("QJ", in, out, limits, &outcome);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("0.05 s limit on a 300,000-point Delaunay: %s after %.3f s\n", message.c_str(), seconds);
    Check(outcome == TetGenOutcome::TimedOut && seconds < 1.0,
      "a call past its time limit (0.05 s) is stopped within 1 s and says so");

    tetgenio in2, out2;
    detail::SetTetGenPoints(in2, points);
    TetGenCallLimits stop;
    stop.keepGoing = []() { return false; };
    detail::CallTetGen("QJ", in2, out2, stop, &outcome);
    Check(outcome == TetGenOutcome::Stopped && out2.numberoftetrahedra == 0,
      "a call whose keepGoing returns false is stopped, with no result");
  }
  // --- No leak of crashed calls ----------------------------------------------
  {
    TetGenOutcome outcome;
    CrashingCall(outcome); // warm up the allocator
    const double before = ResidentMegabytes();
    int crashed = 0;
    for (int i = 0; i < 30; ++i)
    {
      CrashingCall(outcome);
      crashed += outcome == TetGenOutcome::Crashed;
    }
    const double growth = ResidentMegabytes() - before;
    std::printf("30 crashing calls: resident memory %+.2f MB\n", growth);
    Check(crashed == 30 && growth < 20.0, "30 crashing calls grow the host's memory by less than 20 MB");
  }
  // --- The same result in and out of process ---------------------------------
  {
    const SurfaceMesh cube = test::GridCube(3, -0.5, 0.5);
    std::vector<Vec3> points = cube.points;
    for (const Vec3& p : RandomPoints(500, 2))
    {
      points.push_back(0.9 * (p - Vec3::Constant(0.5)));
    }
    TetGenTriangulator isolated(cube.triangles, static_cast<int>(cube.points.size()));
    const TriangulationResult a = isolated.Triangulate(points);
    detail::SetTetGenInProcess(true);
    TetGenTriangulator inProcess(cube.triangles, static_cast<int>(cube.points.size()));
    const TriangulationResult b = inProcess.Triangulate(points);
    detail::SetTetGenInProcess(false);
    Check(a.status == TriangulationStatus::Ok && b.status == TriangulationStatus::Ok && a.tets == b.tets &&
        a.steinerPoints == b.steinerPoints && !a.tets.empty(),
      "the isolated call gives exactly the in-process call's tetrahedra");
  }
  // --- The worker: one process for many calls --------------------------------
  {
    const SurfaceMesh cube = test::GridCube(3, -0.5, 0.5);
    std::vector<Vec3> points = cube.points;
    for (const Vec3& p : RandomPoints(500, 2))
    {
      points.push_back(0.9 * (p - Vec3::Constant(0.5)));
    }
    const int nb = static_cast<int>(cube.points.size());
    const TriangulationResult child = detail::TetGenConstrainedDelaunay(points, cube.triangles, nb, nullptr);
    detail::TetGenWorker worker;
    TetGenCallLimits limits;
    limits.worker = &worker;
    int same = 0;
    for (int call = 0; call < 50; ++call)
    {
      const TriangulationResult r = detail::TetGenConstrainedDelaunay(points, cube.triangles, nb, nullptr, {}, limits);
      same += r.status == TriangulationStatus::Ok && r.tets == child.tets && r.steinerPoints == child.steinerPoints;
    }
    std::printf("worker: %d of 50 calls as the child's, %d process(es) started\n", same, worker.GetStarts());
    Check(child.status == TriangulationStatus::Ok && !child.tets.empty() && same == 50 && worker.GetStarts() == 1,
      "50 calls through one worker process: each gives the child-per-call tetrahedra, one process started");

    tetgenio in, out;
    detail::SetTetGenPoints(in, RandomPoints(300000, 1));
    TetGenCallLimits short_ = limits;
    short_.seconds = 0.05;
    TetGenOutcome outcome = TetGenOutcome::Ok;
    const std::string message = detail::CallTetGen("QJ", in, out, short_, &outcome);
    std::printf("worker past a 0.05 s limit: %s\n", message.c_str());
    const TriangulationResult after = detail::TetGenConstrainedDelaunay(points, cube.triangles, nb, nullptr, {}, limits);
    Check(outcome == TetGenOutcome::TimedOut && after.status == TriangulationStatus::Ok && after.tets == child.tets &&
        worker.GetStarts() == 2,
      "a worker past its time limit is killed; the next call starts a new one and gets the right tetrahedra");
  }
  // --- A Schönhardt prism with interior points --------------------------------
  {
    SurfaceMesh prism;
    const double twist = -25.0 * M_PI / 180.0;
    for (int level = 0; level < 2; ++level)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double a = 2.0 * M_PI * k / 3.0 + level * twist;
        prism.points.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a), level - 0.5);
      }
    }
    prism.triangles = { { 0, 2, 1 }, { 3, 4, 5 } };
    for (int k = 0; k < 3; ++k)
    {
      const int a = k, b = (k + 1) % 3;
      prism.triangles.push_back({ a, b, 3 + a });
      prism.triangles.push_back({ b, 3 + b, 3 + a });
    }
    TetGenTriangulator tetgen(prism.triangles, 6);
    const TriangulationResult cdt = tetgen.Triangulate(prism.points);
    std::printf("Schönhardt prism alone: %s, %zu tets, %zu Steiner points\n",
      cdt.status == TriangulationStatus::Ok ? "ok" : cdt.message.c_str(), cdt.tets.size(),
      cdt.steinerPoints.size());
    Check(cdt.status == TriangulationStatus::Ok && !cdt.steinerPoints.empty(),
      "the Schönhardt prism is tetrahedralised with interior Steiner points");
  }
  return odt::test::Failures() == 0 ? 0 : 1;
}
