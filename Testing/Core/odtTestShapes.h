// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTestShapes.h
 * @brief Small shapes and a check helper for the core tests (no VTK, no files).
 */
#ifndef odtTestShapes_h
#define odtTestShapes_h

#include "odtTestCheck.h"
#include "odtTypes.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

namespace odt
{
namespace test
{

/// The cube [lo, hi]^3, each face an n x n grid of squares split in two,
/// outward oriented.
inline SurfaceMesh GridCube(int n, double lo = -1.0, double hi = 1.0)
{
  SurfaceMesh s;
  std::map<std::tuple<int, int, int>, int> ids;
  const auto id = [&](int i, int j, int k) {
    auto key = std::make_tuple(i, j, k);
    auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    const double h = (hi - lo) / n;
    s.points.emplace_back(lo + h * i, lo + h * j, lo + h * k);
    return ids[key] = static_cast<int>(s.points.size()) - 1;
  };
  const auto quad = [&](int a, int b, int c, int d) {
    s.triangles.push_back({ a, b, c });
    s.triangles.push_back({ a, c, d });
  };
  for (int a = 0; a < n; ++a)
  {
    for (int b = 0; b < n; ++b)
    {
      quad(id(0, a, b), id(0, a, b + 1), id(0, a + 1, b + 1), id(0, a + 1, b));
      quad(id(n, a, b), id(n, a + 1, b), id(n, a + 1, b + 1), id(n, a, b + 1));
      quad(id(a, 0, b), id(a + 1, 0, b), id(a + 1, 0, b + 1), id(a, 0, b + 1));
      quad(id(a, n, b), id(a, n, b + 1), id(a + 1, n, b + 1), id(a + 1, n, b));
      quad(id(a, b, 0), id(a, b + 1, 0), id(a + 1, b + 1, 0), id(a + 1, b, 0));
      quad(id(a, b, n), id(a + 1, b, n), id(a + 1, b + 1, n), id(a, b + 1, n));
    }
  }
  return s;
}

/// What a user checks on an output mesh.
struct MeshValidity
{
  int nonPositiveTets = 0;
  double totalVolume = 0.0;
  bool boundaryMatches = false; ///< boundary faces == input triangles (as vertex sets)
  int missingInputVertices = 0;
};

inline MeshValidity CheckMesh(const TetMesh& mesh, const SurfaceMesh& boundary)
{
  MeshValidity v;
  std::map<std::array<int, 3>, int> faces;
  for (const Tetrahedron& t : mesh.tets)
  {
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]], &d = mesh.points[t[3]];
    const double vol = (b - a).dot((c - a).cross(d - a)) / 6.0;
    v.totalVolume += vol;
    v.nonPositiveTets += !(vol > 0.0);
    const int f[4][3] = { { t[1], t[2], t[3] }, { t[0], t[2], t[3] }, { t[0], t[1], t[3] }, { t[0], t[1], t[2] } };
    for (const auto& face : f)
    {
      std::array<int, 3> key = { face[0], face[1], face[2] };
      std::sort(key.begin(), key.end());
      ++faces[key];
    }
  }
  std::set<std::array<int, 3>> hull, input;
  for (const auto& [key, count] : faces)
  {
    if (count == 1)
    {
      hull.insert(key);
    }
  }
  for (const Triangle& t : boundary.triangles)
  {
    std::array<int, 3> key = t;
    std::sort(key.begin(), key.end());
    input.insert(key);
  }
  v.boundaryMatches = hull == input;
  std::vector<char> used(mesh.points.size(), 0);
  for (const Tetrahedron& t : mesh.tets)
  {
    for (int k : t)
    {
      used[k] = 1;
    }
  }
  for (size_t i = 0; i < boundary.points.size(); ++i)
  {
    v.missingInputVertices += !(i < mesh.points.size() && used[i] && mesh.points[i] == boundary.points[i]);
  }
  return v;
}

} // namespace test
} // namespace odt

#endif
