// SPDX-License-Identifier: BSD-3-Clause
#include "odtTypes.h"

#include <algorithm>

namespace odt
{

Normalisation Normalisation::FromPoints(const std::vector<Vec3>& points)
{
  Normalisation n;
  if (points.empty())
  {
    return n;
  }
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  n.center = 0.5 * (lo + hi);
  const double extent = (hi - lo).maxCoeff();
  n.scale = extent > 0.0 ? extent : 1.0;
  return n;
}

} // namespace odt
