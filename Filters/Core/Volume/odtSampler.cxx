// SPDX-License-Identifier: BSD-3-Clause
#include "odtSampler.h"

#include "odtGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace odt
{

std::string SamplerParameters::check() const
{
  if (!(this->relativeClearance >= 0.0 && this->relativeClearance < 0.25))
  {
    return "the sampler's relative clearance must be in [0, 0.25)";
  }
  if (!(this->minimumClearance >= 0.0) || !std::isfinite(this->minimumClearance))
  {
    return "the sampler's minimum clearance must be finite and non-negative";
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

/// Per tetrahedron: the smallest barycentric coordinate of a sample for each
/// vertex (its distance to the opposite face over that face's height), and
/// the share of the tet's volume they leave, (1 − Σλmin)³ (0: too thin).
struct Shrunken
{
  std::array<double, 4> lambdaMin{};
  double share = 0.0;
};

Shrunken ShrinkTetrahedron(const std::array<Vec3, 4>& x, const SamplerParameters& parameters)
{
  Shrunken s;
  const double volume = SignedVolume(x[0], x[1], x[2], x[3]);
  if (!(volume > 0.0))
  {
    return s;
  }
  double sum = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    // Face opposite vertex i; its height is 3V / area.
    const Vec3& a = x[(i + 1) % 4];
    const Vec3& b = x[(i + 2) % 4];
    const Vec3& c = x[(i + 3) % 4];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const double height = area > 0.0 ? 3.0 * volume / area : 0.0;
    const double absolute = height > 0.0 ? parameters.minimumClearance / height : 1.0;
    s.lambdaMin[i] = std::max(parameters.relativeClearance, absolute);
    sum += s.lambdaMin[i];
  }
  s.share = sum < 1.0 ? std::pow(1.0 - sum, 3) : 0.0;
  return s;
}

} // namespace

SampleResult SampleInteriorPoints(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const DensityField& density, int count, Random& random, const SamplerParameters& parameters,
  const SamplerProgress& progress)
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
  std::vector<Shrunken> shrunken(tets.size());
  std::vector<double> cumulative(tets.size());
  double total = 0.0, volume = 0.0, thinVolume = 0.0;
  for (size_t t = 0; t < tets.size(); ++t)
  {
    const Tetrahedron& T = tets[t];
    const std::array<Vec3, 4> x = { points[T[0]], points[T[1]], points[T[2]], points[T[3]] };
    const double v = std::max(0.0, SignedVolume(x[0], x[1], x[2], x[3]));
    shrunken[t] = ShrinkTetrahedron(x, parameters);
    volume += v;
    thinVolume += shrunken[t].share > 0.0 ? 0.0 : v;
    total += v * shrunken[t].share;
    cumulative[t] = total;
  }
  result.thinFraction = volume > 0.0 ? thinVolume / volume : 1.0;
  if (!(total > 0.0) || result.thinFraction > parameters.maximumThinFraction)
  {
    std::ostringstream m;
    m << "the domain is thinner than the sampling can resolve: " << 100.0 * result.thinFraction
      << "% of its volume lies within " << parameters.minimumClearance
      << " (of the bounding box's largest extent) of the boundary, too close for interior points";
    result.error = m.str();
    return result;
  }
  result.points.reserve(count);
  const double bound = density.UpperBound();
  const long long maxRejections = static_cast<long long>(parameters.maximumRejectionsPerPoint) * count;
  long long rejections = 0;
  long long candidates = 0;
  constexpr long long PollInterval = 4096; // candidates between progress calls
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
    // Uniform barycentric coordinates (sorted uniforms' spacings), mapped
    // affinely onto the shrunken simplex of the tetrahedron.
    double u[3] = { random.Uniform(), random.Uniform(), random.Uniform() };
    std::sort(u, u + 3);
    const double lambda[4] = { u[0], u[1] - u[0], u[2] - u[1], 1.0 - u[2] };
    const Shrunken& s = shrunken[t];
    const double scale = std::cbrt(s.share); // 1 − Σλmin
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < 4; ++k)
    {
      p += (s.lambdaMin[k] + scale * lambda[k]) * points[tets[t][k]];
    }
    const double accept = random.Uniform();
    if (rejections < maxRejections && accept * bound > density.Evaluate(p))
    {
      ++rejections;
      continue;
    }
    result.points.push_back(p);
  }
  return result;
}

} // namespace odt
