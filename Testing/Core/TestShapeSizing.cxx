// SPDX-License-Identifier: BSD-3-Clause
// The shape's size (odtShapeSizing.h), alone: on a 2 x 2 x 0.05 slab the
// size at its middle is its half-thickness (the lfs, within the grid's
// reading error g·spacing·√3 and the pole estimate's 3%) where h₀ asks for
// more, and the floor where h₀/6 is above it; a cube of side 2 (no part
// thinner than two edges, box edges ignored by the pole-angle filter) is not
// refined; a boundary finer than asked grades inward at the gradation:
// μ(centre) = the boundary's edge + g × the distance to it; the density and
// the sampling density are the header's formulas; the count grows and the
// growth bound holds.
#include "odtShapeSizing.h"
#include "odtTestShapes.h"

#include <cmath>
#include <cstdio>

using namespace odt;
using odt::test::Check;

namespace
{

SurfaceMesh Slab(double thickness)
{
  SurfaceMesh s = test::GridCube(8);
  for (Vec3& p : s.points)
  {
    p.z() *= 0.5 * thickness;
  }
  return s;
}

void ThinSlab()
{
  std::printf("--- slab 2 x 2 x 0.05, h0 = 0.12 (floor 0.02)\n");
  UniformDensity uniform;
  ShapeSizing sizing(uniform, 0.12, 1.0, ShapeSizingParameters());
  const std::string error = sizing.AddThinParts(Slab(0.05));
  Check(error.empty(), "the lfs is estimated");
  Check(sizing.Applied() && sizing.ThinSources() > 0, "the slab is thinner than two edges: refined");
  const double mu = sizing.Size(Vec3(0.1, -0.2, 0.0));
  // Reading error: g·spacing·√3 with spacing max(floor, cbrt(box / 1e6)).
  const double reading = 0.4 * 0.02 * std::sqrt(3.0);
  std::printf("  size at the middle %.4f (lfs 0.025, reading error up to %.4f)\n", mu, reading);
  Check(mu >= 0.97 * 0.025 && mu <= 1.03 * 0.025 + reading, "the size in the middle is the half-thickness");
  const Vec3 p(0.1, -0.2, 0.0);
  const double rho = sizing.Density().Evaluate(p);
  const double expected = std::pow(0.12 / std::max(sizing.GetFloor(), sizing.ShapeSize(p)), 5.0);
  Check(std::abs(rho - expected) <= 1e-12 * expected, "rho' = rho_max (h0 / mu)^5");
  const auto* sampled = dynamic_cast<const SampledDensity*>(&sizing.Density());
  Check(sampled && std::abs(sampled->SamplingDensity().Evaluate(p) - std::pow(expected, 0.6)) <= 1e-12 * expected,
    "drawn from rho (rho'/rho)^(3/5)");
  Check(sizing.Density().UpperBound() >= rho, "the upper bound holds");
  // The floor.
  ShapeSizing coarse(uniform, 0.3, 1.0, ShapeSizingParameters());
  coarse.AddThinParts(Slab(0.05));
  Check(std::abs(coarse.Size(p) - 0.05) < 1e-12, "h0 = 0.3: the size stops at the floor h0/6 = 0.05");
  // The count and its bound (a uniform sample of the slab).
  std::vector<Vec3> domain;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      for (int k = 0; k < 5; ++k)
        domain.emplace_back(-0.975 + 0.05 * i, -0.975 + 0.05 * j, -0.02 + 0.01 * k);
  const int plain = ShapedInteriorPoints(domain, 0.2, uniform, 1.0, 0.12, 0);
  const int shaped = ShapedInteriorPoints(domain, 0.2, sizing.Density(), 1.0, 0.12, 0);
  std::printf("  interior points: %d at h0, %d with the shape\n", plain, shaped);
  Check(shaped > 5 * plain, "the thin slab needs several times the points");
  const int bounded = BoundShapeGrowth(sizing, domain, 0.2, 1.0, 0.12, 0, 2 * plain);
  Check(bounded <= 2 * plain && sizing.GetFloor() > 0.02, "the growth bound raises the floor");
}

void Cube()
{
  std::printf("--- cube of side 2, h0 = 0.2\n");
  UniformDensity uniform;
  ShapeSizing sizing(uniform, 0.2, 1.0, ShapeSizingParameters());
  const std::string error = sizing.AddThinParts(test::GridCube(8));
  Check(error.empty(), "the lfs is estimated");
  std::printf("  %d thin sources\n", sizing.ThinSources());
  Check(!sizing.Applied(), "no part thinner than two edges: not refined");
  Check(std::abs(sizing.Size(Vec3(0.9, 0.0, -0.9)) - 0.2) < 1e-12, "the size is h0 everywhere");
}

void FinerBoundary()
{
  std::printf("--- a boundary finer than asked: cube of side 2 with edges 0.5, h0 = 2\n");
  UniformDensity uniform;
  ShapeSizing sizing(uniform, 2.0, 1.0, ShapeSizingParameters());
  const SurfaceMesh cube = test::GridCube(4);
  Check(sizing.AddBoundary(cube).empty() && sizing.Applied() && sizing.BoundarySources() == int(cube.points.size()),
    "every boundary vertex is a source");
  // The face-centre vertices (0, 0, ±1), ... have edges of 0.5 and
  // diagonals of 0.707 (mean between them); the centre is 1 away.
  const double mu = sizing.Size(Vec3::Zero());
  const double spacing = std::cbrt(std::pow(2.2, 3) / 1e6);
  std::printf("  size at the centre %.4f (expected 0.5..0.707 + 0.4, + reading error %.4f)\n", mu,
    0.4 * spacing * std::sqrt(3.0));
  Check(mu >= 0.5 + 0.4 - 1e-9 && mu <= 0.7072 + 0.4 + 0.4 * spacing * std::sqrt(3.0),
    "inside, the size grows from the boundary's at the gradation 0.4");
}

} // namespace

int main()
{
  ThinSlab();
  Cube();
  FinerBoundary();
  return odt::test::Failures() == 0 ? 0 : 1;
}
