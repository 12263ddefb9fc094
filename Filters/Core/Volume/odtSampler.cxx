// SPDX-License-Identifier: BSD-3-Clause
#include "odtSampler.h"

#include "odtGeometry.h"
#include "odtSpatialOrder.h"

#include <algorithm>
#include <cstdint>

namespace odt
{

std::vector<Vec3> SampleInteriorPoints(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const DensityField& density, int count, Random& random, const std::function<bool()>& keepGoing,
  const std::function<bool(const Vec3&)>& admissible)
{
  std::vector<Vec3> samples;
  if (count <= 0 || tets.empty())
  {
    return samples;
  }
  samples.reserve(count);
  std::vector<double> cumulative(tets.size());
  double total = 0.0;
  for (size_t t = 0; t < tets.size(); ++t)
  {
    const Tetrahedron& T = tets[t];
    total += std::max(0.0, SignedVolume(points[T[0]], points[T[1]], points[T[2]], points[T[3]]));
    cumulative[t] = total;
  }
  const double bound = density.UpperBound();
  const long long maxRejections = 1000LL * count;
  long long rejections = 0;
  long long candidates = 0;
  while (static_cast<int>(samples.size()) < count)
  {
    if (keepGoing && (++candidates % 4096) == 0 && !keepGoing())
    {
      break;
    }
    const double pick = random.Uniform() * total;
    const size_t t = std::min<size_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(), tets.size() - 1);
    // Uniform barycentric coordinates: sorted uniforms' spacings.
    double u[3] = { random.Uniform(), random.Uniform(), random.Uniform() };
    std::sort(u, u + 3);
    double lambda[4] = { u[0], u[1] - u[0], u[2] - u[1], 1.0 - u[2] };
    const double margin = 1e-6;
    double sum = 0.0;
    for (double& l : lambda)
    {
      l = std::max(l, margin);
      sum += l;
    }
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < 4; ++k)
    {
      p += lambda[k] / sum * points[tets[t][k]];
    }
    if (admissible && !admissible(p))
    {
      continue;
    }
    const double accept = random.Uniform();
    if (rejections < maxRejections && accept * bound > density.Evaluate(p))
    {
      ++rejections;
      continue;
    }
    samples.push_back(p);
  }
  SortSpatially(samples);
  return samples;
}

} // namespace odt
