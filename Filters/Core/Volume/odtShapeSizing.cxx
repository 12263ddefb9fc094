// SPDX-License-Identifier: BSD-3-Clause
#include "odtShapeSizing.h"

#include "odtConstants.h"
#include "odtGeometry.h"
#include "odtSizeControl.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace odt
{
namespace
{

/// The crease angle of the surface sample (SizingFieldParameters' default).
constexpr double SampleCreaseAngle = 45.0 * M_PI / 180.0;
/// Margin of μ_s's grid around the surface, as a fraction of its largest
/// extent (the sizing field's default).
constexpr double GridMargin = 0.05;
/// Lattice samples per unit area at spacing h: 2/(√3 h²) (equilateral).
constexpr double LatticeDensity = 1.1547005383792515;

/// ρ' = max(ρ, ρ_max·(h₀/max(floor, μ_s))⁵).
class ShapeDensity : public SampledDensity
{
public:
  explicit ShapeDensity(const ShapeSizing& sizing, const DensityField& base, double h0, double rhoMax)
    : Sizing(sizing)
    , Base(base)
    , H0(h0)
    , RhoMax(rhoMax)
    , Sampling(*this)
  {
  }
  double Shape(const Vec3& p) const
  {
    const double mu = std::max(this->Sizing.GetFloor(), this->Sizing.ShapeSize(p));
    return this->RhoMax * std::pow(this->H0 / mu, 5.0);
  }
  double Evaluate(const Vec3& p) const override { return std::max(this->Base.Evaluate(p), this->Shape(p)); }
  double UpperBound() const override
  {
    const double mu = std::max(this->Sizing.GetFloor(), this->Sizing.MinimumShapeSize());
    return std::max(this->Base.UpperBound(), this->RhoMax * std::pow(this->H0 / mu, 5.0));
  }
  const DensityField& SamplingDensity() const override { return this->Sampling; }

private:
  /// ρ·(ρ'/ρ)^(3/5) (see the header).
  class Drawn : public DensityField
  {
  public:
    explicit Drawn(const ShapeDensity& owner)
      : Owner(owner)
    {
    }
    double Evaluate(const Vec3& p) const override
    {
      const double rho = this->Owner.Base.Evaluate(p);
      const double shaped = std::max(rho, this->Owner.Shape(p));
      return rho * std::pow(shaped / rho, VolumeCountExponent);
    }
    double UpperBound() const override
    {
      return std::pow(this->Owner.Base.UpperBound(), 1.0 - VolumeCountExponent) *
        std::pow(this->Owner.UpperBound(), VolumeCountExponent);
    }

  private:
    const ShapeDensity& Owner;
  };

  const ShapeSizing& Sizing;
  const DensityField& Base;
  double H0, RhoMax;
  Drawn Sampling;
};

double SurfaceArea(const SurfaceMesh& s)
{
  double area = 0.0;
  for (const Triangle& t : s.triangles)
  {
    area += 0.5 * AreaVector(s.points[t[0]], s.points[t[1]], s.points[t[2]]).norm();
  }
  return area;
}

} // namespace

ShapeSizing::ShapeSizing(const DensityField& base, double h0, double rhoMax, const ShapeSizingParameters& parameters)
  : Base(base)
  , H0(h0)
  , RhoMax(rhoMax)
  , Parameters(parameters)
  , Floor(h0 * parameters.minimumSizeFraction)
{
  this->Combined = std::make_unique<ShapeDensity>(*this, base, h0, rhoMax);
}

double ShapeSizing::BaseSize(const Vec3& p) const
{
  return this->H0 * std::pow(this->Base.Evaluate(p) / this->RhoMax, VolumeSizeExponent);
}

double ShapeSizing::ShapeSize(const Vec3& p) const
{
  if (this->Mu.empty())
  {
    return std::numeric_limits<double>::infinity();
  }
  const auto& d = this->Grid.dimensions;
  int index[3];
  double weight[3];
  for (int a = 0; a < 3; ++a)
  {
    const double u = std::clamp((p[a] - this->Grid.origin[a]) / this->Grid.spacing[a], 0.0, d[a] - 1.0);
    index[a] = std::min(static_cast<int>(u), d[a] - 2);
    weight[a] = u - index[a];
  }
  double value = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double w = 1.0;
    std::size_t node = 0, stride = 1;
    for (int a = 0; a < 3; ++a)
    {
      const int bit = (corner >> a) & 1;
      w *= bit ? weight[a] : 1.0 - weight[a];
      node += static_cast<std::size_t>(index[a] + bit) * stride;
      stride *= static_cast<std::size_t>(d[a]);
    }
    value += w * this->Mu[node];
  }
  return value;
}

double ShapeSizing::Size(const Vec3& p) const
{
  return std::min(this->BaseSize(p), std::max(this->Floor, this->ShapeSize(p)));
}

void ShapeSizing::Include(const Vec3& p)
{
  this->Lo = this->Seen ? this->Lo.cwiseMin(p) : p;
  this->Hi = this->Seen ? this->Hi.cwiseMax(p) : p;
  this->Seen = true;
}

std::string ShapeSizing::AddThinParts(const SurfaceMesh& surface)
{
  const double area = SurfaceArea(surface);
  // The lfs is resolved down to about the sample spacing: the floor is the
  // finest size used, and the sample is widened when it would be too large.
  const double budget = std::max(1.0, this->Parameters.maximumSamples - static_cast<double>(surface.points.size()));
  const double spacing = std::max(this->Floor, std::sqrt(LatticeDensity * area / budget));
  SurfaceSamples samples = SampleSurface(surface, spacing, SampleCreaseAngle);
  const std::string error = EstimateLocalFeatureSize(samples, nullptr, this->Parameters.minimumPoleAngle);
  if (!error.empty())
  {
    return "the local feature size could not be estimated: " + error;
  }
  for (std::size_t i = 0; i < samples.points.size(); ++i)
  {
    const double mu = samples.lfs[i] / this->Parameters.thicknessScale;
    if (std::isfinite(mu) && mu > 0.0 && mu < this->BaseSize(samples.points[i]))
    {
      this->Sources.points.push_back(samples.points[i]);
      this->Sources.normals.push_back(samples.normals[i]);
      this->Sources.lfs.push_back(mu);
      ++this->NumberOfThinSources;
    }
  }
  for (const Vec3& p : surface.points)
  {
    this->Include(p);
  }
  return this->NumberOfThinSources > 0 ? this->Propagate() : std::string();
}

std::string ShapeSizing::AddDensityGrading(const std::vector<Vec3>& points, double spacing)
{
  if (this->Seen)
  {
    return "the density's gradation must be the first source of a shape sizing";
  }
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  std::vector<double> base(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    base[i] = this->BaseSize(points[i]);
    smallest = std::min(smallest, base[i]);
    largest = std::max(largest, base[i]);
  }
  // One size everywhere (a uniform density) has nothing to grade: the cheap
  // exit, which keeps those meshes bit for bit what they were.
  if (points.empty() || !(largest > smallest * (1.0 + 1e-9)))
  {
    return {};
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (std::isfinite(base[i]) && base[i] > 0.0)
    {
      this->Sources.points.push_back(points[i]);
      this->Sources.normals.push_back(Vec3::UnitZ());
      this->Sources.lfs.push_back(base[i]);
    }
    this->Include(points[i]);
  }
  if (const std::string why = this->Propagate(spacing); !why.empty())
  {
    return why;
  }
  // Applied only where the bound bites (by more than the trilinear reading's
  // noise): otherwise this call leaves the density as it was.
  bool bites = false;
  for (std::size_t i = 0; i < points.size() && !bites; ++i)
  {
    bites = this->ShapeSize(points[i]) < 0.99 * base[i];
  }
  if (!bites)
  {
    // Back to no source at all (nothing came before: see the top).
    this->Sources = SurfaceSamples();
    this->Mu.clear();
    this->Active = false;
    this->Seen = false;
    return {};
  }
  this->NumberOfDensitySources = static_cast<int>(this->Sources.points.size());
  return {};
}

std::string ShapeSizing::AddBoundary(const SurfaceMesh& boundary)
{
  const std::size_t n = boundary.points.size();
  std::vector<double> length(n, 0.0);
  std::vector<int> edges(n, 0);
  for (const Triangle& t : boundary.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      // Each edge is seen from its two triangles: both ends, twice.
      const int a = t[k], b = t[(k + 1) % 3];
      const double l = (boundary.points[a] - boundary.points[b]).norm();
      length[a] += l;
      length[b] += l;
      ++edges[a];
      ++edges[b];
    }
  }
  int added = 0;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (edges[v] == 0)
    {
      continue;
    }
    const double mean = length[v] / edges[v];
    if (mean < this->Parameters.boundaryFinerRatio * this->Size(boundary.points[v]))
    {
      this->Sources.points.push_back(boundary.points[v]);
      this->Sources.normals.push_back(Vec3::UnitZ());
      this->Sources.lfs.push_back(mean);
      ++added;
    }
    this->Include(boundary.points[v]);
  }
  this->NumberOfBoundarySources += added;
  return added > 0 ? this->Propagate() : std::string();
}

std::string ShapeSizing::Propagate(double minimumSpacing)
{
  const Vec3 extent = this->Hi - this->Lo;
  const double margin = GridMargin * extent.maxCoeff();
  const Vec3 lo = this->Lo - Vec3::Constant(margin), hi = this->Hi + Vec3::Constant(margin);
  const Vec3 box = hi - lo;
  // Nodes at about the floor's spacing, coarser when there would be too many:
  // μ_s is g-Lipschitz, so trilinear reading errs by at most g·spacing.
  const double spacing =
    std::max({ this->Floor, minimumSpacing, std::cbrt(box.prod() / this->Parameters.maximumGridPoints) });
  UniformGrid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.dimensions[a] = std::max(2, static_cast<int>(std::ceil(box[a] / spacing)) + 1);
    grid.spacing[a] = box[a] / (grid.dimensions[a] - 1);
  }
  grid.origin = lo;
  std::vector<double> mu, lfs;
  const double large = std::numeric_limits<double>::max() / 4.0;
  if (!ComputeSizingGrid(this->Sources, grid, 1.0, this->Parameters.gradation, 1e-300, large, mu, lfs))
  {
    return "the shape size propagation stopped";
  }
  this->Grid = grid;
  this->Mu = std::move(mu);
  this->MinimumSize = *std::min_element(this->Sources.lfs.begin(), this->Sources.lfs.end());
  this->Active = true;
  return {};
}

int ShapedInteriorPoints(const std::vector<Vec3>& domainPoints, double volume, const DensityField& shaped,
  double rhoMax, double h0, int boundaryPoints)
{
  double sum = 0.0;
  for (const Vec3& p : domainPoints)
  {
    sum += std::pow(shaped.Evaluate(p) / rhoMax, VolumeCountExponent);
  }
  const double effective = volume * sum / std::max<std::size_t>(1, domainPoints.size());
  const double n = effective / (VolumePerVertex * h0 * h0 * h0) - BoundaryVertexShare * boundaryPoints;
  return static_cast<int>(std::clamp(std::round(n), 0.0, static_cast<double>(std::numeric_limits<int>::max())));
}

int BoundShapeGrowth(ShapeSizing& sizing, const std::vector<Vec3>& domainPoints, double volume, double rhoMax,
  double h0, int boundaryPoints, int maximum)
{
  const auto count = [&]() {
    return ShapedInteriorPoints(domainPoints, volume, sizing.Density(), rhoMax, h0, boundaryPoints);
  };
  int n = count();
  if (n <= maximum)
  {
    return n;
  }
  double lo = sizing.GetFloor(), hi = h0;
  for (int step = 0; step < 30 && hi / lo > 1.01; ++step)
  {
    sizing.SetFloor(std::sqrt(lo * hi));
    (count() > maximum ? lo : hi) = sizing.GetFloor();
  }
  sizing.SetFloor(hi);
  n = count();
  return n;
}

void MeasureShapeSizing(const ShapeSizing& sizing, const std::vector<Vec3>& domainPoints, ShapeSizingReport& report)
{
  int refined = 0, floored = 0;
  for (const Vec3& p : domainPoints)
  {
    const double shape = sizing.ShapeSize(p);
    refined += shape < sizing.BaseSize(p) && sizing.GetFloor() < sizing.BaseSize(p) ? 1 : 0;
    floored += shape < sizing.GetFloor() ? 1 : 0;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, domainPoints.size()));
  report.applied = sizing.Applied();
  report.refinedVolumeFraction = refined / n;
  report.flooredVolumeFraction = floored / n;
  report.minimumShapeSize = sizing.Applied() ? sizing.MinimumShapeSize() : 0.0;
  report.floorSize = sizing.GetFloor();
  report.thinSources = sizing.ThinSources();
  report.boundarySources = sizing.BoundarySources();
}

} // namespace odt
