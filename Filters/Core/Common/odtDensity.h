// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtDensity.h
 * @brief The density ρ seen by the core: a positive function of the
 *        normalised coordinates.
 *
 * The VTK layer adapts a vtkImageData (cubic B-spline interpolation) to this
 * interface; tests use analytic densities. Implementations must return
 * finite, strictly positive values everywhere in the domain and an upper
 * bound used by the rejection sampler.
 */
#ifndef odtDensity_h
#define odtDensity_h

#include "odtTypes.h"

#include <functional>
#include <utility>

namespace odt
{

class DensityField
{
public:
  virtual ~DensityField() = default;
  /// ρ at a point given in normalised coordinates; finite and > 0. Called
  /// from several threads at once (the optimiser evaluates the free points
  /// in parallel): an implementation must not change shared state.
  virtual double Evaluate(const Vec3& unitPoint) const = 0;
  /// An upper bound of ρ over the domain (need not be tight).
  virtual double UpperBound() const = 0;
};

/// The default lower bound of a density read from a grid, relative to its
/// maximum: interpolating cubic B-splines undershoot, and ρ must stay
/// positive. 1e-6 is a size ratio of 1e-6^(-1/5) ≈ 16 (h ∝ ρ^(-1/5)),
/// above what the automatic sizing field spans (15).
constexpr double DefaultDensityFloor = 1e-6;
/// The range of that bound.
constexpr double MinimumDensityFloor = 1e-12;

/// ρ ≡ 1.
class UniformDensity : public DensityField
{
public:
  double Evaluate(const Vec3&) const override { return 1.0; }
  double UpperBound() const override { return 1.0; }
};

/// An analytic density, for tests and benchmarks.
class FunctionDensity : public DensityField
{
public:
  FunctionDensity(std::function<double(const Vec3&)> f, double upperBound)
    : Function(std::move(f))
    , Bound(upperBound)
  {
  }
  double Evaluate(const Vec3& p) const override { return this->Function(p); }
  double UpperBound() const override { return this->Bound; }

private:
  std::function<double(const Vec3&)> Function;
  double Bound;
};

/// ρ^exponent of another density (ρ_s = ρ^(4/5) from a volume density).
class PowerDensity : public DensityField
{
public:
  PowerDensity(const DensityField& base, double exponent);
  double Evaluate(const Vec3& p) const override;
  double UpperBound() const override;

private:
  const DensityField& Base;
  double Exponent;
};

} // namespace odt

#endif
