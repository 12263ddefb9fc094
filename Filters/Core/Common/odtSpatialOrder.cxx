// SPDX-License-Identifier: BSD-3-Clause
#include "odtSpatialOrder.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace odt
{

namespace
{
/// Bits per axis of the Morton code (3 × 21 = 63 bits).
constexpr int MortonBits = 21;

std::uint64_t Spread(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
} // namespace

std::vector<int> SpatialOrder(const std::vector<Vec3>& points, int begin, int end)
{
  std::vector<int> order;
  if (end <= begin)
  {
    return order;
  }
  Vec3 lo = points[begin], hi = lo;
  for (int i = begin; i < end; ++i)
  {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  const double cells = static_cast<double>((1u << MortonBits) - 1);
  const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(1e-300));
  std::vector<std::pair<std::uint64_t, int>> keys;
  keys.reserve(end - begin);
  for (int i = begin; i < end; ++i)
  {
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k)
    {
      const auto q = static_cast<std::uint64_t>(std::clamp((points[i][k] - lo[k]) / extent[k], 0.0, 1.0) * cells);
      code |= Spread(q) << k;
    }
    keys.emplace_back(code, i);
  }
  std::sort(keys.begin(), keys.end());
  order.reserve(keys.size());
  for (const auto& key : keys)
  {
    order.push_back(key.second);
  }
  return order;
}

void SortSpatially(std::vector<Vec3>& points)
{
  const std::vector<int> order = SpatialOrder(points, 0, static_cast<int>(points.size()));
  std::vector<Vec3> sorted;
  sorted.reserve(points.size());
  for (int i : order)
  {
    sorted.push_back(points[i]);
  }
  points.swap(sorted);
}

} // namespace odt
