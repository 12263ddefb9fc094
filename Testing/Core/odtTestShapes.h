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
#include <cmath>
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

/// The icosahedron subdivided `levels` times, its vertices on the sphere of
/// radius r centred at the origin, outward oriented.
inline SurfaceMesh Icosphere(int levels, double r = 1.0)
{
  SurfaceMesh s;
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  const double v[12][3] = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 }, { 0, -1, g }, { 0, 1, g },
    { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 }, { -g, 0, -1 }, { -g, 0, 1 } };
  for (const auto& p : v)
  {
    s.points.push_back(Vec3(p[0], p[1], p[2]).normalized());
  }
  s.triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 },
    { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 },
    { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<int, int>, int> mid;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      s.points.push_back((s.points[a] + s.points[b]).normalized());
      return mid[key] = static_cast<int>(s.points.size()) - 1;
    };
    std::vector<Triangle> next;
    for (const Triangle& t : s.triangles)
    {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({ t[0], a, c });
      next.push_back({ t[1], b, a });
      next.push_back({ t[2], c, b });
      next.push_back({ a, b, c });
    }
    s.triangles.swap(next);
  }
  for (Vec3& p : s.points)
  {
    p *= r;
  }
  return s;
}

/// A cylinder tessellated the way CAD exporters do it: `segments` long thin
/// side triangles around (aspect ratio height·segments/(2π·radius)) and fans
/// of slivers on the caps, outward oriented. Its two rims are sharp edges.
inline SurfaceMesh CadCylinder(int segments, double radius = 0.5, double height = 2.0)
{
  SurfaceMesh s;
  for (int k = 0; k < 2; ++k)
  {
    for (int i = 0; i < segments; ++i)
    {
      const double a = 2.0 * 3.14159265358979323846 * i / segments;
      s.points.emplace_back(radius * std::cos(a), radius * std::sin(a), k == 0 ? -0.5 * height : 0.5 * height);
    }
  }
  // The caps are fans from one rim vertex: the worst triangles CAD gives.
  for (int i = 1; i + 1 < segments; ++i)
  {
    s.triangles.push_back({ 0, i + 1, i });
    s.triangles.push_back({ segments, segments + i, segments + i + 1 });
  }
  for (int i = 0; i < segments; ++i)
  {
    const int j = (i + 1) % segments;
    s.triangles.push_back({ i, j, segments + j });
    s.triangles.push_back({ i, segments + j, segments + i });
  }
  return s;
}

/// Builds closed surfaces on an integer lattice as Data/generate_data.py
/// does (LatticeSurface): every lattice point once, each unit square split
/// along the diagonal through its lattice-minimal corner when that corner's
/// coordinate sum is even (a global 3D checkerboard), outward oriented when
/// u × v points outward.
class LatticeSurface
{
public:
  int Vertex(const std::array<int, 3>& key)
  {
    auto it = this->Ids.find(key);
    if (it != this->Ids.end())
    {
      return it->second;
    }
    this->Keys.push_back(key);
    return this->Ids[key] = static_cast<int>(this->Keys.size()) - 1;
  }
  template <typename Skip>
  void AddFace(std::array<int, 3> o, std::array<int, 3> u, std::array<int, 3> v, int ni, int nj, Skip skip)
  {
    for (int b = 0; b < nj; ++b)
    {
      for (int a = 0; a < ni; ++a)
      {
        if (skip(a, b))
        {
          continue;
        }
        std::array<int, 3> p[4];
        for (int k = 0; k < 3; ++k)
        {
          p[0][k] = o[k] + a * u[k] + b * v[k];
          p[1][k] = p[0][k] + u[k];
          p[2][k] = p[0][k] + u[k] + v[k];
          p[3][k] = p[0][k] + v[k];
        }
        const int i0 = this->Vertex(p[0]), i1 = this->Vertex(p[1]), i2 = this->Vertex(p[2]), i3 = this->Vertex(p[3]);
        if ((p[0][0] + p[0][1] + p[0][2]) % 2 == 0)
        {
          this->Triangles.push_back({ i0, i1, i2 });
          this->Triangles.push_back({ i0, i2, i3 });
        }
        else
        {
          this->Triangles.push_back({ i0, i1, i3 });
          this->Triangles.push_back({ i1, i2, i3 });
        }
      }
    }
  }
  /// The surface with point = origin + spacing · key.
  SurfaceMesh Surface(const Vec3& origin, const Vec3& spacing) const
  {
    SurfaceMesh s;
    for (const auto& k : this->Keys)
    {
      s.points.emplace_back(origin[0] + spacing[0] * k[0], origin[1] + spacing[1] * k[1], origin[2] + spacing[2] * k[2]);
    }
    s.triangles = this->Triangles;
    return s;
  }

private:
  std::map<std::array<int, 3>, int> Ids;
  std::vector<std::array<int, 3>> Keys;
  std::vector<Triangle> Triangles;
};

/// Data/lshape.vtp: [-1,1]x[-1,1]x[-0.5,0.5] minus [0,1]x[0,1]x[-0.5,0.5],
/// lattice spacing 1/8 (898 points, 1792 triangles), scaled by `scale`.
inline SurfaceMesh LShape(double scale = 1.0)
{
  LatticeSurface s;
  const std::array<int, 3> X = { 1, 0, 0 }, Y = { 0, 1, 0 }, Z = { 0, 0, 1 };
  const auto notch = [](int a, int b) { return a >= 8 && b >= 8; };
  const auto none = [](int, int) { return false; };
  s.AddFace({ 0, 0, 8 }, X, Y, 16, 16, notch);
  s.AddFace({ 0, 0, 0 }, Y, X, 16, 16, notch);
  s.AddFace({ 0, 0, 0 }, Z, Y, 8, 16, none);
  s.AddFace({ 16, 0, 0 }, Y, Z, 8, 8, none);
  s.AddFace({ 8, 8, 0 }, Y, Z, 8, 8, none);
  s.AddFace({ 0, 0, 0 }, X, Z, 16, 8, none);
  s.AddFace({ 0, 16, 0 }, Z, X, 8, 8, none);
  s.AddFace({ 8, 8, 0 }, Z, X, 8, 8, none);
  return s.Surface(scale * Vec3(-1.0, -1.0, -0.5), Vec3::Constant(scale / 8.0));
}

/// Data/torus.vtp: R = 0.7, r = 0.3, 48 × 18 quads with alternating
/// diagonals (864 points, 1728 triangles), scaled by `scale`.
inline SurfaceMesh Torus(double scale = 1.0, double R = 0.7, double r = 0.3, int nu = 48, int nv = 18)
{
  SurfaceMesh s;
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < nv; ++j)
  {
    const double v = 2.0 * pi * j / nv;
    for (int i = 0; i < nu; ++i)
    {
      const double u = 2.0 * pi * i / nu;
      const double rho = R + r * std::cos(v);
      s.points.push_back(scale * Vec3(rho * std::cos(u), rho * std::sin(u), r * std::sin(v)));
    }
  }
  const auto id = [&](int i, int j) { return (j % nv) * nu + (i % nu); };
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const int p0 = id(i, j), p1 = id(i + 1, j), p2 = id(i + 1, j + 1), p3 = id(i, j + 1);
      if ((i + j) % 2 == 0)
      {
        s.triangles.push_back({ p0, p1, p2 });
        s.triangles.push_back({ p0, p2, p3 });
      }
      else
      {
        s.triangles.push_back({ p0, p1, p3 });
        s.triangles.push_back({ p1, p2, p3 });
      }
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
