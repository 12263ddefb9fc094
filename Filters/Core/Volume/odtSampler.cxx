// SPDX-License-Identifier: BSD-3-Clause
#include "odtSampler.h"

#include "odtGeometry.h"
#include "odtSpatialOrder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace odt
{

std::string SamplerParameters::check() const
{
  if (!(this->minimumClearance >= 0.0) || !std::isfinite(this->minimumClearance) || !(this->margin >= 0.0) ||
    !std::isfinite(this->margin))
  {
    return "the sampler's clearances must be finite and non-negative";
  }
  if (!(this->thicknessFraction >= 0.0 && this->thicknessFraction <= 0.2))
  {
    return "the sampler's thickness fraction must be in [0, 0.2]";
  }
  if (this->maximumRejectionsPerPoint < 0)
  {
    return "the sampler's rejection budget must be non-negative";
  }
  if (!(this->maximumThinFraction >= 0.0 && this->maximumThinFraction <= 1.0))
  {
    return "the sampler's thin fraction must be in [0, 1]";
  }
  return {};
}

namespace
{

/// The smallest barycentric coordinate of a candidate (it never starts on a
/// face of its tetrahedron).
constexpr double BarycentricFloor = 1e-6;

/// Candidates between progress calls.
constexpr long long PollInterval = 4096;

/// Smallest height and inradius of a tetrahedron of volume `volume`.
void Heights(const Vec3 (&x)[4], double volume, double& smallestHeight, double& inradius)
{
  double largestArea = 0.0, areaSum = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    const Vec3& a = x[(i + 1) % 4];
    const Vec3& b = x[(i + 2) % 4];
    const Vec3& c = x[(i + 3) % 4];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    largestArea = std::max(largestArea, area);
    areaSum += area;
  }
  smallestHeight = largestArea > 0.0 ? 3.0 * volume / largestArea : 0.0;
  inradius = areaSum > 0.0 ? 3.0 * volume / areaSum : 0.0;
}

} // namespace

SampleResult SampleInteriorPoints(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const DensityField& density, int count, Random& random, const SamplerParameters& parameters,
  const BoundaryDistance& distance, const SamplerProgress& progress)
{
  SampleResult result;
  if (const std::string why = parameters.check(); !why.empty())
  {
    result.error = why;
    return result;
  }
  if (count <= 0 || tets.empty())
  {
    return result;
  }
  // Tetrahedra by volume; those whose inradius is below the minimum
  // clearance cannot hold a point and get no weight.
  std::vector<double> cumulative(tets.size()), clearance(tets.size());
  double total = 0.0, volume = 0.0, thinVolume = 0.0;
  for (size_t t = 0; t < tets.size(); ++t)
  {
    const Tetrahedron& T = tets[t];
    const Vec3 x[4] = { points[T[0]], points[T[1]], points[T[2]], points[T[3]] };
    const double v = std::max(0.0, SignedVolume(x[0], x[1], x[2], x[3]));
    double smallestHeight = 0.0, inradius = 0.0;
    Heights(x, v, smallestHeight, inradius);
    const bool thin = distance && inradius <= parameters.minimumClearance;
    volume += v;
    thinVolume += thin ? v : 0.0;
    total += thin ? 0.0 : v;
    cumulative[t] = total;
    clearance[t] = std::max(
      parameters.minimumClearance, std::min(parameters.margin, parameters.thicknessFraction * smallestHeight));
  }
  result.thinFraction = volume > 0.0 ? thinVolume / volume : 1.0;
  if (!(total > 0.0) || result.thinFraction > parameters.maximumThinFraction)
  {
    std::ostringstream m;
    m << "the domain is thinner than the sampling can resolve: " << 100.0 * result.thinFraction
      << "% of its volume is in tetrahedra thinner than " << 2.0 * parameters.minimumClearance
      << " (of the bounding box's largest extent), too thin for interior points";
    result.error = m.str();
    return result;
  }
  result.points.reserve(count);
  const double bound = density.UpperBound();
  const long long maxRejections = static_cast<long long>(parameters.maximumRejectionsPerPoint) * count;
  long long rejections = 0;
  long long candidates = 0;
  while (static_cast<int>(result.points.size()) < count)
  {
    if (progress && (++candidates % PollInterval) == 0 &&
      !progress(static_cast<double>(result.points.size()) / count))
    {
      result.aborted = true;
      break;
    }
    const double pick = random.Uniform() * total;
    const size_t t = std::min<size_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(), tets.size() - 1);
    // Uniform barycentric coordinates: sorted uniforms' spacings.
    double u[3] = { random.Uniform(), random.Uniform(), random.Uniform() };
    std::sort(u, u + 3);
    double lambda[4] = { u[0], u[1] - u[0], u[2] - u[1], 1.0 - u[2] };
    double sum = 0.0;
    for (double& l : lambda)
    {
      l = std::max(l, BarycentricFloor);
      sum += l;
    }
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < 4; ++k)
    {
      p += lambda[k] / sum * points[tets[t][k]];
    }
    if (distance && distance(p, clearance[t]) < clearance[t])
    {
      continue;
    }
    const double accept = random.Uniform();
    if (rejections < maxRejections && accept * bound > density.Evaluate(p))
    {
      ++rejections;
      continue;
    }
    result.points.push_back(p);
  }
  SortSpatially(result.points);
  return result;
}

} // namespace odt
