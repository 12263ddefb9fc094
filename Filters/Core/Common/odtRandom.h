// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtRandom.h
 * @brief A seeded random source whose sequence is the same on every platform
 *        and standard library (std::uniform_real_distribution is not), so the
 *        same RandomSeed gives the same mesh everywhere.
 */
#ifndef odtRandom_h
#define odtRandom_h

#include "odtConstants.h"
#include "odtTypes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace odt
{

class Random
{
public:
  explicit Random(std::uint64_t seed)
    : Engine(seed)
  {
  }
  /// Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(this->Engine() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * this->Uniform(); }

private:
  std::mt19937_64 Engine;
};

/// A direction uniformly distributed on the unit sphere (z = cos θ uniform
/// in [-1, 1), φ uniform in [0, 2π)): two draws, in that order.
inline Vec3 RandomUnitVector(Random& random)
{
  const double z = random.Uniform(-1.0, 1.0), phi = random.Uniform(0.0, 2.0 * Pi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

} // namespace odt

#endif
