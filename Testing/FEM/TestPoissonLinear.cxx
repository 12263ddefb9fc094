// SPDX-License-Identifier: BSD-3-Clause
// The P1 Poisson solver of odtPoisson.h where the answer is known exactly:
//  - the quadrature: Degree5TetRule integrates every monomial x^a y^b z^c of
//    degree <= 5 exactly on the reference tetrahedron and on a random one
//    (exact values from a! b! c! / (a+b+c+3)! after the affine map, expanded
//    symbolically), and is not exact at degree 6 (so the test can fail);
//  - the structured meshes: counts, orientation, conformity, boundary nodes;
//  - a linear exact solution is in the P1 space, so u_h = u up to rounding:
//    L2 and H1 errors < 1e-10 on the Kuhn cube, the centred cube and a
//    randomly perturbed Kuhn cube, with both linear solvers;
//  - invalid meshes are refused.
#include "odtFemTestUtilities.h"
#include "odtPoisson.h"
#include "odtRandom.h"
#include "odtStructuredCube.h"

#include <cmath>
#include <cstdio>
#include <map>

using namespace odt;
using namespace odt::fem;
using odt::fem::test::Check;

namespace
{

/// A polynomial in the reference coordinates ξ = (ξ1, ξ2, ξ3): exponents -> coefficient.
using Polynomial = std::map<std::array<int, 3>, double>;

Polynomial Multiply(const Polynomial& p, const Polynomial& q)
{
  Polynomial r;
  for (const auto& [ep, cp] : p)
  {
    for (const auto& [eq, cq] : q)
    {
      r[{ ep[0] + eq[0], ep[1] + eq[1], ep[2] + eq[2] }] += cp * cq;
    }
  }
  return r;
}

double Factorial(int n)
{
  double f = 1.0;
  for (int k = 2; k <= n; ++k)
  {
    f *= k;
  }
  return f;
}

/// ∫ ξ1^a ξ2^b ξ3^c over the reference tetrahedron {ξ >= 0, Σξ <= 1}.
double ReferenceMonomialIntegral(int a, int b, int c)
{
  return Factorial(a) * Factorial(b) * Factorial(c) / Factorial(a + b + c + 3);
}

/// Exact ∫_T x^a y^b z^c: with x = x0 + J ξ the integrand is a polynomial in
/// ξ, integrated term by term on the reference tetrahedron, times |det J|.
double ExactMonomialIntegral(const std::array<Vec3, 4>& x, int a, int b, int c)
{
  Eigen::Matrix3d jacobian;
  jacobian << x[1] - x[0], x[2] - x[0], x[3] - x[0];
  Polynomial coordinate[3];
  for (int d = 0; d < 3; ++d)
  {
    coordinate[d][{ 0, 0, 0 }] = x[0][d];
    coordinate[d][{ 1, 0, 0 }] = jacobian(d, 0);
    coordinate[d][{ 0, 1, 0 }] = jacobian(d, 1);
    coordinate[d][{ 0, 0, 1 }] = jacobian(d, 2);
  }
  Polynomial integrand{ { { 0, 0, 0 }, 1.0 } };
  const int exponents[3] = { a, b, c };
  for (int d = 0; d < 3; ++d)
  {
    for (int e = 0; e < exponents[d]; ++e)
    {
      integrand = Multiply(integrand, coordinate[d]);
    }
  }
  double sum = 0.0;
  for (const auto& [e, coefficient] : integrand)
  {
    sum += coefficient * ReferenceMonomialIntegral(e[0], e[1], e[2]);
  }
  return std::abs(jacobian.determinant()) * sum;
}

/// Largest relative error of Degree5TetRule over the monomials of exactly
/// the given total degree on tetrahedron x.
double WorstMonomialError(const std::array<Vec3, 4>& x, int degree)
{
  double worst = 0.0;
  for (int a = 0; a <= degree; ++a)
  {
    for (int b = 0; a + b <= degree; ++b)
    {
      const int c = degree - a - b;
      const double exact = ExactMonomialIntegral(x, a, b, c);
      const double quadrature = IntegrateOverTet(
        x, [=](const Vec3& p) { return std::pow(p.x(), a) * std::pow(p.y(), b) * std::pow(p.z(), c); });
      worst = std::max(worst, std::abs(quadrature - exact) / std::max(std::abs(exact), 1e-300));
    }
  }
  return worst;
}

void TestQuadrature()
{
  std::printf("-- quadrature: Walkington 14-point, degree 5\n");
  const TetQuadratureRule& rule = Degree5TetRule();
  double weightSum = 0.0, smallestWeight = 1.0, smallestCoordinate = 1.0, worstCoordinateSum = 0.0;
  for (size_t q = 0; q < rule.weights.size(); ++q)
  {
    weightSum += rule.weights[q];
    smallestWeight = std::min(smallestWeight, rule.weights[q]);
    double coordinateSum = 0.0;
    for (double l : rule.barycentric[q])
    {
      smallestCoordinate = std::min(smallestCoordinate, l);
      coordinateSum += l;
    }
    worstCoordinateSum = std::max(worstCoordinateSum, std::abs(coordinateSum - 1.0));
  }
  std::printf("   %zu points, weight sum %.17g, smallest weight %.3g, smallest barycentric %.3g\n",
    rule.weights.size(), weightSum, smallestWeight, smallestCoordinate);
  Check(rule.weights.size() == 14 && rule.degree == 5, "14 points, degree 5");
  Check(std::abs(weightSum - 1.0) < 1e-15, "weights sum to 1");
  Check(worstCoordinateSum < 1e-15, "barycentric coordinates sum to 1");
  Check(smallestWeight > 0.0 && smallestCoordinate > 0.0, "positive weights, points inside");

  odt::Random rng(20140101);
  std::array<Vec3, 4> randomTet;
  for (Vec3& p : randomTet)
  {
    p = Vec3(rng.Uniform(-2.0, 3.0), rng.Uniform(-1.0, 2.0), rng.Uniform(0.5, 4.0));
  }
  const std::array<Vec3, 4> reference = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1) };
  double worstReference = 0.0, worstRandom = 0.0;
  for (int degree = 0; degree <= 5; ++degree)
  {
    const double eRef = WorstMonomialError(reference, degree);
    const double eRandom = WorstMonomialError(randomTet, degree);
    std::printf("   degree %d: worst relative error %.2e (reference), %.2e (random tet)\n", degree, eRef, eRandom);
    worstReference = std::max(worstReference, eRef);
    worstRandom = std::max(worstRandom, eRandom);
  }
  const double degree6 = WorstMonomialError(reference, 6);
  std::printf("   degree 6: worst relative error %.2e (reference): not exact, as expected\n", degree6);
  Check(worstReference < 1e-13, "monomials of degree <= 5 exact on the reference tetrahedron");
  Check(worstRandom < 1e-11, "monomials of degree <= 5 exact on a random tetrahedron");
  Check(degree6 > 1e-6, "degree 6 is not exact (the check above can fail)");
}

void TestMeshes()
{
  std::printf("-- structured meshes\n");
  for (int n : { 1, 3, 6 })
  {
    for (bool centred : { false, true })
    {
      const TetMesh mesh = centred ? CentredStructuredCube(n) : StructuredCube(n);
      const fem::test::MeshValidity v = fem::test::CheckMesh(mesh);
      const int grid = (n + 1) * (n + 1) * (n + 1);
      const int interiorGrid = (n - 1) * (n - 1) * (n - 1);
      const int expectedPoints = grid + (centred ? n * n * n : 0);
      const int expectedTets = (centred ? 12 : 6) * n * n * n;
      const std::vector<int> boundary = BoundaryNodes(mesh);
      bool boundaryIsPrefix = static_cast<int>(boundary.size()) == mesh.numberOfBoundaryPoints;
      for (size_t i = 0; boundaryIsPrefix && i < boundary.size(); ++i)
      {
        boundaryIsPrefix = boundary[i] == static_cast<int>(i);
      }
      std::printf("   %s n=%d: %zu points, %zu tets, volume %.15g, boundary area %.15g, %zu boundary nodes\n",
        centred ? "centred" : "Kuhn   ", n, mesh.points.size(), mesh.tets.size(), v.totalVolume, v.boundaryArea,
        boundary.size());
      const bool ok = static_cast<int>(mesh.points.size()) == expectedPoints &&
        static_cast<int>(mesh.tets.size()) == expectedTets && v.nonPositiveTets == 0 && v.overSharedFaces == 0 &&
        v.boundaryFaces == 12 * n * n && std::abs(v.totalVolume - 8.0) < 1e-12 &&
        std::abs(v.boundaryArea - 24.0) < 1e-12 && static_cast<int>(boundary.size()) == grid - interiorGrid &&
        boundaryIsPrefix;
      Check(ok, "counts, positive orientation, conforming faces, boundary nodes first");
    }
  }
  const TetMesh paperSized = CentredStructuredCube(16);
  std::printf("   CentredStructuredCube(16) has %zu vertices (the paper's Table 1: 9009)\n", paperSized.points.size());
  Check(paperSized.points.size() == 9009, "centred n=16 has the paper's vertex count");
}

PoissonProblem LinearProblem()
{
  PoissonProblem p;
  p.u = [](const Vec3& x) { return 1.0 + 2.0 * x.x() - 3.0 * x.y() + 0.5 * x.z(); };
  p.gradU = [](const Vec3&) { return Vec3(2.0, -3.0, 0.5); };
  p.f = [](const Vec3&) { return 0.0; };
  p.g = p.u;
  return p;
}

void CheckLinearExact(const char* name, const TetMesh& mesh, LinearSolver solver)
{
  PoissonOptions options;
  options.solver = solver;
  const PoissonProblem problem = LinearProblem();
  const PoissonResult r = SolvePoisson(mesh, problem, options);
  double worstNodal = 0.0;
  for (size_t v = 0; v < mesh.points.size() && r.ok; ++v)
  {
    worstNodal = std::max(worstNodal, std::abs(r.uh[v] - problem.u(mesh.points[v])));
  }
  std::printf("   %-28s %-5s: %5d unknowns, %4d Dirichlet, L2 %.2e, H1 %.2e, max nodal %.2e, iterations %d%s%s\n",
    name, solver == LinearSolver::SimplicialLDLT ? "LDLT" : "CG", r.unknowns, r.dirichletNodes, r.l2Error,
    r.h1Error, worstNodal, r.iterations, r.ok ? "" : ", error: ", r.error.c_str());
  Check(r.ok && r.l2Error < 1e-10 && r.h1Error < 1e-10 && worstNodal < 1e-10,
    "linear u reproduced to rounding (L2, H1, nodal < 1e-10)");
}

void TestLinearSolution()
{
  std::printf("-- linear exact solution u = 1 + 2x - 3y + 0.5z\n");
  const int n = 8;
  const TetMesh kuhn = StructuredCube(n);
  const TetMesh perturbed = fem::test::PerturbInterior(kuhn, 0.2 * 2.0 / n, 7);
  const fem::test::MeshValidity v = fem::test::CheckMesh(perturbed);
  std::printf("   perturbed mesh (interior moved by <= 0.2 h): %d non-positive tets, volume %.15g\n",
    v.nonPositiveTets, v.totalVolume);
  Check(v.nonPositiveTets == 0 && std::abs(v.totalVolume - 8.0) < 1e-12, "perturbed mesh still valid");
  for (LinearSolver solver : { LinearSolver::SimplicialLDLT, LinearSolver::ConjugateGradient })
  {
    CheckLinearExact("StructuredCube(8)", kuhn, solver);
    CheckLinearExact("StructuredCube(8), perturbed", perturbed, solver);
    CheckLinearExact("CentredStructuredCube(5)", CentredStructuredCube(5), solver);
  }
  // One tetrahedron: every node is a Dirichlet node, nothing to solve.
  TetMesh single;
  single.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1) };
  single.tets = { { 0, 1, 2, 3 } };
  const PoissonResult r = SolvePoisson(single, LinearProblem());
  Check(r.ok && r.unknowns == 0 && r.dirichletNodes == 4 && r.l2Error < 1e-14, "single tetrahedron: no unknowns");
}

void TestInvalidMeshes()
{
  std::printf("-- invalid input is refused\n");
  TetMesh inverted = StructuredCube(2);
  std::swap(inverted.tets[5][0], inverted.tets[5][1]);
  PoissonResult r = SolvePoisson(inverted, PaperProblem());
  std::printf("   inverted tet: %s\n", r.error.c_str());
  Check(!r.ok, "a negatively oriented tetrahedron is an error");

  TetMesh outOfRange = StructuredCube(2);
  outOfRange.tets[0][2] = static_cast<int>(outOfRange.points.size());
  r = SolvePoisson(outOfRange, PaperProblem());
  std::printf("   bad index: %s\n", r.error.c_str());
  Check(!r.ok && BoundaryNodes(outOfRange).empty(), "an index out of range is an error");

  PoissonProblem noData;
  r = SolvePoisson(StructuredCube(2), noData);
  Check(!r.ok, "no boundary data is an error");
}

} // namespace

int main()
{
  TestQuadrature();
  TestMeshes();
  TestLinearSolution();
  TestInvalidMeshes();
  std::printf("%d failure(s)\n", fem::test::Failures());
  return fem::test::Failures() == 0 ? 0 : 1;
}
