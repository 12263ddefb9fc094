// SPDX-License-Identifier: BSD-3-Clause
#include "odtStructuredCube.h"

#include <algorithm>
#include <utility>

namespace odt
{
namespace fem
{

namespace
{

/// Grid numbering with the boundary vertices first, as TetMesh expects.
struct Grid
{
  int n;
  double lo, h;
  std::vector<int> index; ///< (i, j, k) -> point index

  Grid(int cells, double lower, double upper, TetMesh& mesh)
    : n(cells)
    , lo(lower)
    , h((upper - lower) / cells)
    , index((cells + 1) * (cells + 1) * (cells + 1), -1)
  {
    const auto onBoundary = [cells](int i, int j, int k) {
      return i == 0 || j == 0 || k == 0 || i == cells || j == cells || k == cells;
    };
    for (int pass = 0; pass < 2; ++pass)
    {
      const bool boundaryPass = pass == 0;
      for (int k = 0; k <= n; ++k)
      {
        for (int j = 0; j <= n; ++j)
        {
          for (int i = 0; i <= n; ++i)
          {
            if (onBoundary(i, j, k) == boundaryPass)
            {
              this->index[this->Flat(i, j, k)] = static_cast<int>(mesh.points.size());
              mesh.points.push_back(this->Position(i, j, k));
            }
          }
        }
      }
      if (boundaryPass)
      {
        mesh.numberOfBoundaryPoints = static_cast<int>(mesh.points.size());
      }
    }
  }

  int Flat(int i, int j, int k) const { return i + (n + 1) * (j + (n + 1) * k); }
  int operator()(int i, int j, int k) const { return this->index[this->Flat(i, j, k)]; }
  Vec3 Position(double i, double j, double k) const { return Vec3(lo + h * i, lo + h * j, lo + h * k); }
};

double SignedVolume(const TetMesh& mesh, const Tetrahedron& t)
{
  const Vec3& x0 = mesh.points[t[0]];
  return (mesh.points[t[1]] - x0).dot((mesh.points[t[2]] - x0).cross(mesh.points[t[3]] - x0));
}

} // namespace

TetMesh StructuredCube(int n, double lo, double hi)
{
  TetMesh mesh;
  if (n < 1)
  {
    return mesh;
  }
  const Grid grid(n, lo, hi, mesh);
  // The 3! axis orders of the Kuhn paths and their parities: the tetrahedron
  // (0, e_a, e_a + e_b, e_a + e_b + e_c) has signed volume sign(a b c) · h³/6,
  // so odd permutations get two vertices swapped.
  const int orders[6][3] = { { 0, 1, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 0, 2, 1 }, { 2, 1, 0 }, { 1, 0, 2 } };
  mesh.tets.reserve(6 * n * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        for (int o = 0; o < 6; ++o)
        {
          int corner[3] = { i, j, k };
          Tetrahedron t;
          t[0] = grid(corner[0], corner[1], corner[2]);
          for (int step = 0; step < 3; ++step)
          {
            ++corner[orders[o][step]];
            t[step + 1] = grid(corner[0], corner[1], corner[2]);
          }
          if (o >= 3)
          {
            std::swap(t[1], t[2]);
          }
          mesh.tets.push_back(t);
        }
      }
    }
  }
  return mesh;
}

TetMesh CentredStructuredCube(int n, double lo, double hi)
{
  TetMesh mesh;
  if (n < 1)
  {
    return mesh;
  }
  const Grid grid(n, lo, hi, mesh);
  mesh.tets.reserve(12 * n * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const int centre = static_cast<int>(mesh.points.size());
        mesh.points.push_back(grid.Position(i + 0.5, j + 0.5, k + 0.5));
        // Each face of the cell: the axis it is normal to and its side.
        for (int axis = 0; axis < 3; ++axis)
        {
          for (int side = 0; side < 2; ++side)
          {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const auto corner = [&](int du, int dv) {
              int c[3] = { i, j, k };
              c[axis] += side;
              c[u] += du;
              c[v] += dv;
              return grid(c[0], c[1], c[2]);
            };
            // Cut along the diagonal through the face's lowest corner (0, 0):
            // it depends on the face only, so both cells sharing it agree.
            const int c00 = corner(0, 0), c10 = corner(1, 0), c11 = corner(1, 1), c01 = corner(0, 1);
            for (const Tetrahedron& candidate :
              { Tetrahedron{ centre, c00, c10, c11 }, Tetrahedron{ centre, c00, c11, c01 } })
            {
              Tetrahedron t = candidate;
              // Orientation by the sign of the volume rather than by case
              // analysis of axis and side: it cannot be wrong for any face.
              if (SignedVolume(mesh, t) < 0.0)
              {
                std::swap(t[2], t[3]);
              }
              mesh.tets.push_back(t);
            }
          }
        }
      }
    }
  }
  return mesh;
}

} // namespace fem
} // namespace odt
