// SPDX-License-Identifier: BSD-3-Clause
// What the TetGen guard costs (odtTetGenCall.h): the same constrained
// Delaunay tetrahedralisation (a cube's boundary, 6 x 16 x 16 x 2 triangles,
// plus N random interior points) in-process and in a forked child, with the
// host holding 0 MB or more of touched memory (a large ParaView session:
// fork copies the page tables of every resident page).
//
//   build/bin/odt_tetgen_isolation_benchmark [--points N,N,...] [--ballast MB,MB,...] [--repeat R]
//
// Prints a Markdown table: host resident memory, points, the mean time of
// one in-process call and of one isolated call (R calls each, alternated),
// their ratio, and the isolated call's overhead in milliseconds.
#include "odtRandom.h"
#include "odtTetGenCall.h"
#include "odtTriangulator.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>
#include <unistd.h>

namespace
{

using Clock = std::chrono::steady_clock;

std::vector<int> ParseList(const char* text)
{
  std::vector<int> values;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ','))
  {
    values.push_back(std::atoi(item.c_str()));
  }
  return values;
}

/// The cube [-0.5, 0.5]^3, each face an n x n grid split into triangles.
odt::SurfaceMesh GridCube(int n)
{
  odt::SurfaceMesh s;
  std::map<std::tuple<int, int, int>, int> ids;
  const auto id = [&](int i, int j, int k) {
    const auto key = std::make_tuple(i, j, k);
    const auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    s.points.emplace_back(-0.5 + double(i) / n, -0.5 + double(j) / n, -0.5 + double(k) / n);
    return ids[key] = static_cast<int>(s.points.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          int v[4];
          const int corner[4][2] = { { a, b }, { a + 1, b }, { a + 1, b + 1 }, { a, b + 1 } };
          for (int c = 0; c < 4; ++c)
          {
            int x[3];
            x[axis] = side * n;
            x[(axis + 1) % 3] = corner[c][0];
            x[(axis + 2) % 3] = corner[c][1];
            v[c] = id(x[0], x[1], x[2]);
          }
          // Outward: counter-clockwise seen from outside.
          if (side == 1)
          {
            s.triangles.push_back({ v[0], v[1], v[2] });
            s.triangles.push_back({ v[0], v[2], v[3] });
          }
          else
          {
            s.triangles.push_back({ v[0], v[2], v[1] });
            s.triangles.push_back({ v[0], v[3], v[2] });
          }
        }
      }
    }
  }
  return s;
}

double ResidentMegabytes()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double MeanCall(const odt::SurfaceMesh& cube, const std::vector<odt::Vec3>& points, bool inProcess, int repeat)
{
  odt::detail::SetTetGenInProcess(inProcess);
  double total = 0.0;
  for (int r = 0; r < repeat; ++r)
  {
    odt::TetGenTriangulator tetgen(cube.triangles, static_cast<int>(cube.points.size()));
    const auto start = Clock::now();
    const odt::TriangulationResult result = tetgen.Triangulate(points);
    total += std::chrono::duration<double>(Clock::now() - start).count();
    if (result.status != odt::TriangulationStatus::Ok)
    {
      std::fprintf(stderr, "TetGen failed: %s\n", result.message.c_str());
      std::exit(1);
    }
  }
  odt::detail::SetTetGenInProcess(false);
  return total / repeat;
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<int> counts = { 0, 1000, 10000, 100000 };
  std::vector<int> ballasts = { 0, 500, 2000 };
  int repeat = 5;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--points"))
      counts = ParseList(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--ballast"))
      ballasts = ParseList(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat"))
      repeat = std::max(1, std::atoi(argv[i + 1]));
    else
    {
      std::fprintf(stderr, "usage: %s [--points N,...] [--ballast MB,...] [--repeat R]\n", argv[0]);
      return 2;
    }
  }
  const odt::SurfaceMesh cube = GridCube(16);
  std::printf("| host resident MB | boundary + interior points | in-process s | isolated s | isolated / in-process | "
              "overhead ms |\n|---:|---:|---:|---:|---:|---:|\n");
  std::vector<char> ballast;
  for (int megabytes : ballasts)
  {
    // Touched, so that every page is resident and fork copies its entry.
    ballast.assign(static_cast<std::size_t>(megabytes) << 20, 1);
    for (int n : counts)
    {
      odt::Random random(7);
      std::vector<odt::Vec3> points = cube.points;
      for (int i = 0; i < n; ++i)
      {
        points.emplace_back(0.98 * (random.Uniform() - 0.5), 0.98 * (random.Uniform() - 0.5),
          0.98 * (random.Uniform() - 0.5));
      }
      MeanCall(cube, points, true, 1); // warm up
      const double inProcess = MeanCall(cube, points, true, repeat);
      const double isolated = MeanCall(cube, points, false, repeat);
      std::printf("| %.0f | %zu | %.4f | %.4f | %.2f | %.1f |\n", ResidentMegabytes(), points.size(), inProcess,
        isolated, isolated / inProcess, 1000.0 * (isolated - inProcess));
      std::fflush(stdout);
    }
  }
  return 0;
}
