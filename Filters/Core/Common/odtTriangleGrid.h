// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTriangleGrid.h
 * @brief A uniform grid of cells, each listing the triangles whose bounding
 *        box overlaps it: the closest-point and crossing queries of the
 *        boundary guard and of the remesher's reference surface.
 *
 * The grid stores triangle indices only (compressed rows: the triangles of a
 * cell in increasing order); the points and triangles stay with the caller,
 * which also chooses the frame (origin, cell size, cells per axis).
 */
#ifndef odtTriangleGrid_h
#define odtTriangleGrid_h

#include "odtTypes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

namespace odt
{

class TriangleGrid
{
public:
  TriangleGrid() = default;
  /// Buckets `triangles` (indices into `points`) in the grid of `dims` cells
  /// of size `cellSize` from `origin`.
  TriangleGrid(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, const Vec3& origin,
    double cellSize, const std::array<int, 3>& dims);

  const Vec3& GetOrigin() const { return this->Origin; }
  double GetCellSize() const { return this->CellSize; }
  const std::array<int, 3>& GetDims() const { return this->Dims; }

  int CellIndex(int i, int j, int k) const { return (k * this->Dims[1] + j) * this->Dims[0] + i; }
  /// The cell containing p, clamped to the grid (NaN coordinates: cell 0).
  void CellOf(const Vec3& p, int c[3]) const;

  /// True when some cell overlapping the box [lo, hi] lists a triangle (a
  /// false answer proves that no triangle's bounding box meets the box).
  bool AnyInBox(const Vec3& lo, const Vec3& hi) const;

  /// Calls f(triangle index) for every triangle listed in cell `cell`.
  template <typename F>
  void ForEachInCell(int cell, F&& f) const
  {
    for (int e = this->CellStart[cell]; e < this->CellStart[cell + 1]; ++e)
    {
      f(this->CellTriangles[e]);
    }
  }

  /// Calls visit(cell index) for every cell that overlaps the box [lo, hi],
  /// until a call returns false; returns false when one did.
  template <typename F>
  bool ForEachCellInBox(const Vec3& lo, const Vec3& hi, F&& visit) const
  {
    int a[3], b[3];
    this->CellOf(lo, a);
    this->CellOf(hi, b);
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i)
        {
          if (!visit(this->CellIndex(i, j, k)))
          {
            return false;
          }
        }
    return true;
  }

  /// Calls f(triangle index) for every triangle listed in a cell that
  /// overlaps the box [lo, hi] (a triangle may be seen more than once).
  template <typename F>
  void ForEachInBox(const Vec3& lo, const Vec3& hi, F&& f) const
  {
    this->ForEachCellInBox(lo, hi, [&](int cell) {
      this->ForEachInCell(cell, f);
      return true;
    });
  }

  /**
   * Nearest-triangle search: calls f(triangle index) for the triangles of the
   * cells around p, shell by shell of cells (Chebyshev rings 0, 1, ...),
   * and stops after the first ring beyond which nothing can be closer than
   * `best` (a squared distance that f lowers as it finds closer triangles).
   */
  template <typename F>
  void ForEachOutwards(const Vec3& p, const double& best, F&& f) const
  {
    int c[3];
    this->CellOf(p, c);
    const int maxRing = std::max({ this->Dims[0], this->Dims[1], this->Dims[2] });
    for (int r = 0; r <= maxRing; ++r)
    {
      for (int k = std::max(0, c[2] - r); k <= std::min(this->Dims[2] - 1, c[2] + r); ++k)
        for (int j = std::max(0, c[1] - r); j <= std::min(this->Dims[1] - 1, c[1] + r); ++j)
          for (int i = std::max(0, c[0] - r); i <= std::min(this->Dims[0] - 1, c[0] + r); ++i)
          {
            if (std::max({ std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2]) }) != r)
            {
              continue; // only the shell of ring r
            }
            this->ForEachInCell(this->CellIndex(i, j, k), f);
          }
      // Everything not visited yet lies outside the box of cells within ring
      // r: its distance from p bounds the distance to any such triangle.
      double reach = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
      {
        if (c[k] - r > 0)
        {
          reach = std::min(reach, p[k] - (this->Origin[k] + (c[k] - r) * this->CellSize));
        }
        if (c[k] + r < this->Dims[k] - 1)
        {
          reach = std::min(reach, this->Origin[k] + (c[k] + r + 1) * this->CellSize - p[k]);
        }
      }
      if (best <= reach * reach || std::isinf(reach))
      {
        break;
      }
    }
  }

private:
  Vec3 Origin = Vec3::Zero();
  double CellSize = 1.0;
  std::array<int, 3> Dims = { 1, 1, 1 };
  std::vector<int> CellStart{ 0, 0 }; ///< CSR offsets into CellTriangles
  std::vector<int> CellTriangles;
};

} // namespace odt

#endif
