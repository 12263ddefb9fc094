// SPDX-License-Identifier: BSD-3-Clause
// The boundary remesher (Algorithm 1 step 1) on its own: sharp features kept
// exactly, shape kept, triangle quality, density following, and a valid
// (closed, manifold, oriented) output on a CAD-style bad input.
#include "odtSurfaceCheck.h"
#include "odtSurfaceRemesher.h"
#include "odtTestShapes.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

using odt::test::Check;

namespace
{

/// Distance from p to the surface of the cube [-1, 1]^3.
double DistanceToCube(const odt::Vec3& p)
{
  const odt::Vec3 q = p.cwiseAbs();
  const double outside = (q - odt::Vec3::Ones()).cwiseMax(0.0).norm();
  if (outside > 0.0)
  {
    return outside;
  }
  return 1.0 - q.maxCoeff();
}

void Report(const char* name, const odt::SurfaceRemeshResult& r, double seconds)
{
  std::printf("%s: %zu vertices, %zu triangles, %d feature edges, %d curves, %d corners, %d iterations, %.2f s\n"
              "  before: min angle %.2f, mean min angle %.2f, %d below 30\n"
              "  after:  min angle %.2f, mean min angle %.2f, max angle %.2f, %d below 30\n",
    name, r.surface.points.size(), r.surface.triangles.size(), r.featureEdges, r.featureCurves, r.corners,
    r.iterations, seconds, r.before.minAngle, r.before.meanMinAngle, r.before.below30, r.after.minAngle,
    r.after.meanMinAngle, r.after.maxAngle, r.after.below30);
}

odt::SurfaceRemeshResult Remesh(const char* name, const odt::SurfaceMesh& input, const odt::DensityField& density,
  const odt::SurfaceRemeshParameters& parameters)
{
  const auto start = std::chrono::steady_clock::now();
  odt::SurfaceRemeshResult r = odt::RemeshSurface(input, density, parameters);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.error.empty())
  {
    std::printf("%s: error: %s\n", name, r.error.c_str());
  }
  Report(name, r, seconds);
  return r;
}

/// The output passes the same checks as the mesher's input, unchanged.
bool ValidSurface(const odt::SurfaceMesh& s)
{
  odt::SurfaceMesh copy = s;
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(copy);
  if (!report.ok)
  {
    std::printf("  surface check: %s\n", report.message.c_str());
  }
  return report.ok && report.reorientedTriangles == 0 && !report.flipped;
}

void TestCube()
{
  // 12 triangles: the coarsest cube, nothing like the output's sizes.
  const odt::SurfaceMesh cube = odt::test::GridCube(1);
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = 1500;
  odt::UniformDensity uniform;
  const odt::SurfaceRemeshResult r = Remesh("cube", cube, uniform, p);
  Check(r.error.empty(), "cube: remeshed without error");
  Check(r.featureEdges == 12 && r.featureCurves == 12, "cube: 12 feature edges forming 12 curves");
  Check(r.corners == 8, "cube: 8 corners in the output");
  int cornersFound = 0;
  for (const odt::Vec3& c : cube.points)
  {
    for (const odt::Vec3& q : r.surface.points)
    {
      cornersFound += q == c; // exactly, not within a tolerance
    }
  }
  Check(cornersFound == 8, "cube: every corner is an output vertex, exactly");
  double worst = 0.0;
  for (const odt::Vec3& q : r.surface.points)
  {
    worst = std::max(worst, std::abs(DistanceToCube(q)));
  }
  std::printf("  largest distance of a vertex to the cube: %.3g\n", worst);
  Check(worst <= 1e-12, "cube: every output vertex within 1e-12 of the cube");
  // Edges are kept: the output edges lying on the 12 cube edges (two
  // coordinates at ±1) add up to 12 × 2.
  double featureLength = 0.0;
  for (const odt::Triangle& t : r.surface.triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      const odt::Vec3& a = r.surface.points[t[i]];
      const odt::Vec3& b = r.surface.points[t[(i + 1) % 3]];
      int onEdge = 0;
      for (int k = 0; k < 3; ++k)
      {
        onEdge += std::abs(a[k]) == 1.0 && b[k] == a[k];
      }
      if (onEdge >= 2)
      {
        featureLength += 0.5 * (a - b).norm(); // each edge is seen from its two triangles
      }
    }
  }
  std::printf("  length of output edges on the cube's edges: %.15g\n", featureLength);
  Check(std::abs(featureLength - 24.0) < 1e-9, "cube: the 12 edges are covered by output edges (total length 24)");
  const double volume = odt::SignedVolume(r.surface);
  std::printf("  enclosed volume %.15g\n", volume);
  Check(std::abs(volume - 8.0) < 1e-9, "cube: enclosed volume 8 (within 1e-9)");
  Check(ValidSurface(r.surface), "cube: output closed, manifold, oriented, free of self-intersections");
  const int n = static_cast<int>(r.surface.points.size());
  Check(std::abs(n - p.numberOfPoints) < 0.1 * p.numberOfPoints, "cube: vertex count within 10% of the request");
  // The 90° corners of the faces are split into two or three triangles, so
  // angles near 30° are forced there: the bound is lower than on smooth parts.
  Check(r.after.minAngle >= 25.0, "cube: minimum triangle angle >= 25 degrees");
  Check(r.after.meanMinAngle >= 48.0, "cube: mean smallest angle >= 48 degrees (near-equilateral)");
  // Reproducible: the jitter has a fixed seed and every pass a fixed order.
  const odt::SurfaceRemeshResult again = odt::RemeshSurface(cube, uniform, p);
  Check(again.surface.points == r.surface.points && again.surface.triangles == r.surface.triangles,
    "cube: a second run gives the identical surface");
}

void TestSphere()
{
  const odt::SurfaceMesh sphere = odt::test::Icosphere(5); // 10242 vertices, sagitta < 4e-4
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = 2000;
  odt::UniformDensity uniform;
  const odt::SurfaceRemeshResult r = Remesh("sphere", sphere, uniform, p);
  Check(r.error.empty(), "sphere: remeshed without error");
  Check(r.featureEdges == 0 && r.corners == 0, "sphere: no features");
  double worst = 0.0;
  for (const odt::Vec3& q : r.surface.points)
  {
    worst = std::max(worst, std::abs(q.norm() - 1.0));
  }
  std::printf("  largest |‖x‖ - 1|: %.3g\n", worst);
  Check(worst < 5e-4, "sphere: every vertex on the sphere within 5e-4 (the input's faceting)");
  Check(ValidSurface(r.surface), "sphere: output closed, manifold, oriented, free of self-intersections");
  Check(r.after.minAngle >= 30.0, "sphere: minimum triangle angle >= 30 degrees");
  Check(r.after.meanMinAngle >= 50.0, "sphere: mean smallest angle >= 50 degrees");
}

void TestCadCylinder()
{
  // Long thin side triangles (aspect ~20) and sliver fans on the caps.
  const odt::SurfaceMesh cylinder = odt::test::CadCylinder(64);
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = 1500;
  odt::UniformDensity uniform;
  const odt::SurfaceRemeshResult r = Remesh("cad cylinder", cylinder, uniform, p);
  Check(r.error.empty(), "cad cylinder: remeshed without error");
  Check(r.before.minAngle < 5.0, "cad cylinder: the input is bad (minimum angle below 5 degrees)");
  Check(r.featureCurves == 2, "cad cylinder: the two rims are the feature curves");
  Check(ValidSurface(r.surface), "cad cylinder: output closed, manifold, oriented, free of self-intersections");
  Check(r.after.minAngle >= 30.0, "cad cylinder: minimum triangle angle >= 30 degrees after remeshing");
  double worst = 0.0;
  for (const odt::Vec3& q : r.surface.points)
  {
    const double radial = std::hypot(q[0], q[1]);
    const double d = std::abs(q[2]) >= 1.0 - 1e-12 ? std::max(0.0, radial - 0.5) : std::abs(radial - 0.5);
    worst = std::max(worst, std::min(d, std::abs(std::abs(q[2]) - 1.0)));
  }
  // The input is a 64-gon prism: its faceting (sagitta 0.5(1 - cos(π/64)) = 6e-4) is the tolerance.
  Check(worst < 6.1e-4, "cad cylinder: vertices on the cylinder within its faceting");
}

void TestDensity()
{
  // ρ_s = exp(3x) on the sphere: edges should scale as ρ_s^(-1/4).
  const odt::SurfaceMesh sphere = odt::test::Icosphere(5);
  odt::FunctionDensity density([](const odt::Vec3& x) { return std::exp(3.0 * x[0]); }, std::exp(3.0));
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = 3000;
  const odt::SurfaceRemeshResult r = Remesh("graded sphere", sphere, density, p);
  Check(r.error.empty(), "graded sphere: remeshed without error");
  // Least-squares slope of log(edge length) against log(ρ at the midpoint).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const odt::Triangle& t : r.surface.triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      const odt::Vec3& a = r.surface.points[t[i]];
      const odt::Vec3& b = r.surface.points[t[(i + 1) % 3]];
      const double x = std::log(density.Evaluate(0.5 * (a + b)));
      const double y = std::log((a - b).norm());
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++n;
    }
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("  slope of log edge length against log density: %.4f (ideal -0.25)\n", slope);
  Check(std::abs(slope + 0.25) < 0.03, "graded sphere: edge length follows rho^(-1/4) (slope within 0.03)");
  Check(r.after.minAngle >= 25.0, "graded sphere: minimum triangle angle >= 25 degrees");
  Check(ValidSurface(r.surface), "graded sphere: output closed, manifold, oriented");
}

void TestParameters()
{
  odt::SurfaceRemeshParameters p;
  Check(p.check().empty(), "parameters: the defaults are valid");
  p.numberOfPoints = 3;
  Check(!p.check().empty(), "parameters: fewer than 4 points refused");
  p = {};
  p.featureAngle = 200;
  Check(!p.check().empty(), "parameters: a feature angle above 180 refused");
  p = {};
  p.targetEdgeLength = -1;
  Check(!p.check().empty(), "parameters: a negative target edge length refused");
  odt::UniformDensity uniform;
  p = {};
  p.iterations = 0;
  const odt::SurfaceRemeshResult r = odt::RemeshSurface(odt::test::GridCube(1), uniform, p);
  Check(!r.error.empty() && r.surface.triangles.empty(), "parameters: RemeshSurface refuses invalid parameters");
}

} // namespace

int main()
{
  TestParameters();
  TestCube();
  TestSphere();
  TestCadCylinder();
  TestDensity();
  return odt::test::Failures() == 0 ? 0 : 1;
}
