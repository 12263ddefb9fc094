// SPDX-License-Identifier: BSD-3-Clause
#include "odtTriangleGrid.h"

#include <utility>

namespace odt
{

TriangleGrid::TriangleGrid(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
  const Vec3& origin, double cellSize, const std::array<int, 3>& dims)
  : Origin(origin)
  , CellSize(cellSize)
  , Dims(dims)
{
  const std::size_t cells = static_cast<std::size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  std::vector<std::pair<int, int>> entries; // (cell, triangle)
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Triangle& T = triangles[t];
    Vec3 tlo = points[T[0]], thi = tlo;
    for (int i = 1; i < 3; ++i)
    {
      tlo = tlo.cwiseMin(points[T[i]]);
      thi = thi.cwiseMax(points[T[i]]);
    }
    this->ForEachCellInBox(tlo, thi, [&](int cell) {
      entries.emplace_back(cell, static_cast<int>(t));
      return true;
    });
  }
  std::sort(entries.begin(), entries.end());
  this->CellStart.assign(cells + 1, 0);
  this->CellTriangles.resize(entries.size());
  for (std::size_t e = 0; e < entries.size(); ++e)
  {
    ++this->CellStart[entries[e].first + 1];
    this->CellTriangles[e] = entries[e].second;
  }
  for (std::size_t c = 0; c < cells; ++c)
  {
    this->CellStart[c + 1] += this->CellStart[c];
  }
}

void TriangleGrid::CellOf(const Vec3& p, int c[3]) const
{
  // floor(f) clamped to [0, dims − 1], NaN to 0, without the libm call that
  // std::floor is on the x86-64 baseline (this was 4% of an ODT run): for
  // f > 0 truncation is floor, everything else (negative, NaN) is cell 0.
  for (int k = 0; k < 3; ++k)
  {
    const double f = (p[k] - this->Origin[k]) / this->CellSize;
    const double last = static_cast<double>(this->Dims[k] - 1);
    c[k] = !(f > 0.0) ? 0 : (f >= last ? this->Dims[k] - 1 : static_cast<int>(f));
  }
}

bool TriangleGrid::AnyInBox(const Vec3& lo, const Vec3& hi) const
{
  return !this->ForEachCellInBox(
    lo, hi, [&](int cell) { return this->CellStart[cell + 1] == this->CellStart[cell]; });
}

} // namespace odt
