// SPDX-License-Identifier: BSD-3-Clause
// Energy (4.1) and gradient (4.6) of odtEnergy.h:
//  - against central finite differences on random point sets, on a fixed
//    triangulation (the energy is smooth there), with a linear density (the
//    quadrature is exact, so is the gradient) and a Gaussian density (the
//    gradient is the paper's approximation: small error, shrinking with h);
//  - uniform density against the closed form (3.2);
//  - Delaunay consistency: of the two triangulations of 5 points related by
//    a 2-3 flip, the Delaunay one has the lower energy.
#include "odtEnergy.h"
#include "odtRandom.h"
#include "odtTestShapes.h"

#include <cmath>
#include <cstdio>

using namespace odt;
using odt::test::Check;

namespace
{

struct RandomMesh
{
  std::vector<Vec3> points;
  std::vector<Tetrahedron> tets;
  size_t firstFree = 0;
};

/// Random points in a cube of side `side`, Delaunay-triangulated by TetGen
/// (the boundary is the cube with a boundaryGrid^2 grid on each face).
RandomMesh MakeRandomMesh(int n, double side, std::uint64_t seed, int boundaryGrid = 1)
{
  SurfaceMesh cube = test::GridCube(boundaryGrid, -0.5 * side, 0.5 * side);
  RandomMesh m;
  m.points = cube.points;
  m.firstFree = cube.points.size();
  Random rng(seed);
  for (int i = 0; i < n; ++i)
  {
    m.points.emplace_back(rng.Uniform(-0.45, 0.45) * side, rng.Uniform(-0.45, 0.45) * side,
      rng.Uniform(-0.45, 0.45) * side);
  }
  TetGenTriangulator tri(cube.triangles, static_cast<int>(cube.points.size()));
  TriangulationResult r = tri.Triangulate(m.points);
  m.tets = r.tets;
  return m;
}

std::vector<double> Evaluate(const DensityField& rho, const std::vector<Vec3>& points)
{
  std::vector<double> d;
  for (const Vec3& p : points)
  {
    d.push_back(rho.Evaluate(p));
  }
  return d;
}

/// Largest relative error of the analytic gradient against central finite
/// differences over the free points, on a fixed mesh.
double GradientError(const RandomMesh& m, const DensityField& rho, double h)
{
  std::vector<Vec3> grad;
  MeshEnergy(m.points, m.tets, Evaluate(rho, m.points), &grad);
  double worst = 0.0, scale = 0.0;
  for (size_t i = m.firstFree; i < m.points.size(); ++i)
  {
    scale = std::max(scale, grad[i].norm());
  }
  for (size_t i = m.firstFree; i < m.points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      std::vector<Vec3> plus = m.points, minus = m.points;
      plus[i][k] += h;
      minus[i][k] -= h;
      const double fd = (MeshEnergy(plus, m.tets, Evaluate(rho, plus)) -
                          MeshEnergy(minus, m.tets, Evaluate(rho, minus))) /
        (2 * h);
      worst = std::max(worst, std::abs(fd - grad[i][k]) / scale);
    }
  }
  return worst;
}

} // namespace

int main()
{
  // Linear density: the linear quadrature is exact, so (4.6) is the exact
  // gradient. Central differences with h = 1e-6 are accurate to ~1e-9
  // relative; 1e-6 leaves room for rounding.
  {
    RandomMesh m = MakeRandomMesh(40, 1.0, 1);
    FunctionDensity linear([](const Vec3& p) { return 2.0 + p.x() - 0.5 * p.y() + 0.8 * p.z(); }, 4.0);
    const double err = GradientError(m, linear, 1e-6);
    std::printf("linear density: max relative gradient error %.3e\n", err);
    Check(err < 1e-6, "gradient matches finite differences for a linear density (rel. error < 1e-6)");
  }
  // A Gaussian: (4.6) is the derivative of the energy with the exact ρ; the
  // discrete energy interpolates ρ linearly, and the difference of the two
  // derivatives is of relative order h²|∇²ρ|/ρ. The boundary grid is refined
  // with the points so that every tet shrinks: halving h must divide the
  // error by about 4 (we ask for 2.5).
  {
    FunctionDensity gauss([](const Vec3& p) { return std::exp(-p.squaredNorm()); }, 1.0);
    RandomMesh coarse = MakeRandomMesh(100, 1.0, 2, 4);
    RandomMesh fine = MakeRandomMesh(800, 1.0, 3, 8);
    const double errCoarse = GradientError(coarse, gauss, 1e-6);
    const double errFine = GradientError(fine, gauss, 1e-6);
    std::printf("gaussian density: max relative gradient error %.3e (100 pts), %.3e (800 pts)\n", errCoarse,
      errFine);
    Check(errFine < 0.05, "gradient close to finite differences for a Gaussian density (< 5% at 800 points)");
    Check(errFine < errCoarse / 2.5, "the Gaussian-density gradient error shrinks like h^2 under refinement");
  }
  // Uniform density: (4.6) reduces to the closed form (3.2),
  // ∂E/∂x_i = (2/(d+1)) Σ_τ |τ| (x_i − c_τ), d = 3, with c_τ computed here
  // the textbook way (solving for the circumcentre) as an independent check.
  {
    RandomMesh m = MakeRandomMesh(30, 2.0, 4);
    UniformDensity one;
    std::vector<Vec3> grad;
    MeshEnergy(m.points, m.tets, Evaluate(one, m.points), &grad);
    std::vector<Vec3> closed(m.points.size(), Vec3::Zero());
    for (const Tetrahedron& t : m.tets)
    {
      Eigen::Matrix3d A;
      Eigen::Vector3d b;
      for (int r = 0; r < 3; ++r)
      {
        const Vec3 e = m.points[t[r + 1]] - m.points[t[0]];
        A.row(r) = 2.0 * e.transpose();
        b[r] = e.squaredNorm();
      }
      const Vec3 c = m.points[t[0]] + A.fullPivLu().solve(b);
      const double vol = SignedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
      for (int k = 0; k < 4; ++k)
      {
        closed[t[k]] += 0.5 * vol * (m.points[t[k]] - c);
      }
    }
    double worst = 0.0, scale = 0.0;
    for (size_t i = 0; i < grad.size(); ++i)
    {
      worst = std::max(worst, (grad[i] - closed[i]).norm());
      scale = std::max(scale, closed[i].norm());
    }
    std::printf("uniform density vs closed form (3.2): max relative difference %.3e\n", worst / scale);
    Check(worst / scale < 1e-9, "uniform-density gradient equals the closed form (3.2)");
  }
  // Energy of a single regular-ish tet against the definition, by a
  // high-order check: for ρ ≡ 1, E_τ = |τ|/20 Σ_{i<j} |x_i − x_j|², the
  // known value of ∫_τ (f_I − |x|²).
  {
    const std::vector<Vec3> p = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1) };
    const double e = MeshEnergy(p, { { 0, 1, 2, 3 } }, { 1, 1, 1, 1 });
    // Σ edge² = 3·1 + 3·2 = 9, |τ| = 1/6: E = 9/120.
    Check(std::abs(e - 9.0 / 120.0) < 1e-15, "unit-density energy of the corner tet is 9/120");
    // Translation invariance (our form has no |x|² cancellation).
    std::vector<Vec3> q = p;
    for (Vec3& v : q)
    {
      v += Vec3(1e3, -2e3, 5e2);
    }
    const double eq = MeshEnergy(q, { { 0, 1, 2, 3 } }, { 1, 1, 1, 1 });
    Check(std::abs(eq - e) < 1e-12, "the energy is translation invariant");
  }
  // Delaunay consistency (Theorem 3.1): five points, two tets sharing a face
  // (a, b, c) with apexes d and e, versus the three tets around the edge de.
  // Which one is Delaunay depends on whether e is inside the circumsphere of
  // (a, b, c, d); the Delaunay one must have the lower energy, for both
  // placements and a non-constant density.
  {
    FunctionDensity rho([](const Vec3& p) { return 1.0 + 0.5 * p.x() + 0.3 * p.z() * p.z(); }, 2.0);
    const Vec3 a(1, 0, 0), b(-0.5, 0.8660254, 0), c(-0.5, -0.8660254, 0);
    for (double height : { 0.3, 2.0 })
    {
      // Flat pair (height 0.3: e inside the sphere of abcd) vs tall pair.
      const std::vector<Vec3> pts = { a, b, c, Vec3(0.05, 0.02, height), Vec3(-0.03, 0.01, -height) };
      const std::vector<double> d = Evaluate(rho, pts);
      std::vector<Tetrahedron> two = { { 0, 1, 2, 3 }, { 0, 2, 1, 4 } };
      std::vector<Tetrahedron> three = { { 0, 1, 3, 4 }, { 1, 2, 3, 4 }, { 2, 0, 3, 4 } };
      for (auto* set : { &two, &three })
      {
        for (Tetrahedron& t : *set)
        {
          if (SignedVolume(pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]) < 0)
          {
            std::swap(t[2], t[3]);
          }
        }
      }
      // Delaunay test: is e inside the circumsphere of (a, b, c, d)?
      const Vec3 offset = WeightedCircumcentreOffset(a, b, c, pts[3]);
      const double vol = SignedVolume(a, b, c, pts[3]);
      const Vec3 centre = a + offset / vol;
      const bool twoIsDelaunay = (pts[4] - centre).norm() > (a - centre).norm();
      const double e2 = MeshEnergy(pts, two, d), e3 = MeshEnergy(pts, three, d);
      std::printf("height %.1f: E(2 tets) = %.6f, E(3 tets) = %.6f, Delaunay: %s\n", height, e2, e3,
        twoIsDelaunay ? "2 tets" : "3 tets");
      Check(twoIsDelaunay ? e2 < e3 : e3 < e2, "the Delaunay configuration has the lower energy");
    }
  }
  return odt::test::Failures() == 0 ? 0 : 1;
}
