// SPDX-License-Identifier: BSD-3-Clause
#include "odtSizeControl.h"

#include "odtConstants.h"
#include "odtGeometry.h"
#include "odtRandom.h"
#include "odtSampler.h"
#include "odtSurfaceComponents.h"
#include "odtTriangulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace odt
{
namespace
{

/// Seed of the domain samples: any fixed value (the estimate must not
/// depend on the user's RandomSeed, so that sizes are the same for all).
constexpr std::uint64_t DomainSampleSeed = 20141;

/// ∫ max(ρ, floor)/ρ_max)^(3/5) dV from the samples' densities.
double EffectiveVolume(const std::vector<double>& rho, double rhoMax, double floor, double volume)
{
  double sum = 0.0;
  for (const double r : rho)
  {
    sum += std::pow(std::max(r, floor) / rhoMax, VolumeCountExponent);
  }
  return volume * sum / std::max<std::size_t>(1, rho.size());
}

/// The density floor of a cap H when the edge where ρ = ρ_max is h₀.
double CapFloor(double rhoMax, double h0, double cap)
{
  return cap > 0.0 ? rhoMax * std::pow(h0 / cap, -1.0 / VolumeSizeExponent) : 0.0;
}

} // namespace

DomainSample SampleDomain(const SurfaceMesh& boundary, int count)
{
  DomainSample sample;
  const SurfaceNesting nesting = AnalyseNesting(boundary);
  if (!nesting.error.empty())
  {
    sample.error = nesting.error;
    return sample;
  }
  TetGenTriangulator tetgen(boundary.triangles, static_cast<int>(boundary.points.size()), nesting.HolePoints());
  const TriangulationResult cdt = tetgen.Triangulate(boundary.points);
  if (cdt.status != TriangulationStatus::Ok || cdt.tets.empty())
  {
    sample.error = "the constrained Delaunay tetrahedralisation of the boundary failed: " + cdt.message;
    return sample;
  }
  std::vector<Vec3> points = boundary.points;
  points.insert(points.end(), cdt.steinerPoints.begin(), cdt.steinerPoints.end());
  for (const Tetrahedron& t : cdt.tets)
  {
    sample.volume += SignedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
  }
  UniformDensity uniform;
  Random random(DomainSampleSeed);
  sample.points = SampleInteriorPoints(points, cdt.tets, uniform, count, random).points;
  return sample;
}

SizePlan PlanSizes(const DomainSample& sample, const SurfaceMesh& boundary, const DensityField& density,
  const MesherParameters& size, int numberOfBoundaryPoints)
{
  SizePlan plan;
  plan.error = sample.error;
  if (!plan.error.empty())
  {
    return plan;
  }
  plan.volume = sample.volume;
  std::vector<double> rho(sample.points.size());
  for (std::size_t i = 0; i < rho.size(); ++i)
  {
    rho[i] = density.Evaluate(sample.points[i]);
    plan.densityMaximum = std::max(plan.densityMaximum, rho[i]);
  }
  for (const Vec3& p : boundary.points)
  {
    plan.densityMaximum = std::max(plan.densityMaximum, density.Evaluate(p));
  }
  if (!(plan.densityMaximum > 0.0) || !(plan.volume > 0.0))
  {
    plan.error = "the domain has no volume or the density is not positive in it";
    return plan;
  }
  const double rhoMax = plan.densityMaximum, cap = size.maximumEdgeLength;
  // Vertices the domain holds at edge length h₀ (the cap included).
  const auto vertices = [&](double h0) {
    return EffectiveVolume(rho, rhoMax, CapFloor(rhoMax, h0, cap), plan.volume) /
      (VolumePerVertex * h0 * h0 * h0);
  };
  const double boundaryShare = BoundaryVertexShare * static_cast<double>(numberOfBoundaryPoints);
  if (size.targetEdgeLength > 0.0)
  {
    // Beyond the cap, the cap is the edge length everywhere.
    plan.edgeLength = cap > 0.0 ? std::min(size.targetEdgeLength, cap) : size.targetEdgeLength;
    const double interior = vertices(plan.edgeLength) - boundaryShare;
    plan.numberOfInteriorPoints =
      static_cast<int>(std::clamp(std::round(interior), 0.0, static_cast<double>(std::numeric_limits<int>::max())));
  }
  else
  {
    plan.numberOfInteriorPoints = size.numberOfInteriorPoints;
    const double wanted = std::max(1.0, static_cast<double>(size.numberOfInteriorPoints) + boundaryShare);
    // vertices(h₀) decreases with h₀: bisection in log h₀ between an edge
    // far too small and one far too large for the domain (or the cap: with
    // h₀ ≥ H every edge is H).
    double lo = 1e-6 * std::cbrt(plan.volume), hi = cap > 0.0 ? cap : 10.0 * std::cbrt(plan.volume);
    if (cap > 0.0 && vertices(cap) > wanted)
    {
      // The cap needs more points than asked: it is a maximum, so it wins.
      plan.edgeLength = cap;
      plan.numberOfInteriorPoints = static_cast<int>(std::min(
        std::round(vertices(cap) - boundaryShare), static_cast<double>(std::numeric_limits<int>::max())));
      plan.warning = "the maximum edge length needs " + std::to_string(plan.numberOfInteriorPoints) +
        " interior points, more than the " + std::to_string(size.numberOfInteriorPoints) + " asked: using " +
        std::to_string(plan.numberOfInteriorPoints);
    }
    else
    {
      for (int step = 0; step < 100 && hi / lo > 1.0 + 1e-12; ++step)
      {
        const double mid = std::sqrt(lo * hi);
        (vertices(mid) > wanted ? lo : hi) = mid;
      }
      plan.edgeLength = std::sqrt(lo * hi);
    }
  }
  plan.densityFloor = cap > 0.0 ? CapFloor(rhoMax, plan.edgeLength, cap) : 0.0;
  return plan;
}

double SurfaceEdgeLengthScale(const SizePlan& plan, const DensityField& surfaceDensity)
{
  const double bound = std::max(surfaceDensity.UpperBound(), 1e-300);
  return plan.edgeLength * std::pow(std::pow(plan.densityMaximum, SurfaceDensityExponent) / bound, 0.25);
}

int MatchingSurfacePoints(
  const DomainSample& domain, const SurfaceMesh& boundary, const DensityField& density, int interiorPoints)
{
  if (!domain.error.empty() || domain.points.empty())
  {
    return 0;
  }
  double mean = 0.0;
  for (const Vec3& p : domain.points)
  {
    mean += std::pow(density.Evaluate(p), VolumeCountExponent);
  }
  mean /= static_cast<double>(domain.points.size());
  double area = 0.0;
  for (const Triangle& t : boundary.triangles)
  {
    const Vec3 &a = boundary.points[t[0]], &b = boundary.points[t[1]], &c = boundary.points[t[2]];
    area += 0.5 * AreaVector(a, b, c).norm() * std::pow(density.Evaluate((a + b + c) / 3.0), SurfaceCountExponent);
  }
  // k = 1.14: measured (see the header).
  const double n = 1.14 * area * std::pow(interiorPoints / (mean * domain.volume), 2.0 / 3.0);
  return std::max(4, static_cast<int>(std::lround(n)));
}

FlooredDensity::FlooredDensity(const DensityField& base, double floor)
  : Base(base)
  , Floor(floor)
{
}

double FlooredDensity::Evaluate(const Vec3& p) const
{
  return std::max(this->Base.Evaluate(p), this->Floor);
}

double FlooredDensity::UpperBound() const
{
  return std::max(this->Base.UpperBound(), this->Floor);
}

} // namespace odt
