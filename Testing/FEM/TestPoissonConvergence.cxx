// SPDX-License-Identifier: BSD-3-Clause
// Convergence of the P1 Poisson solver of odtPoisson.h on structured cubes:
//  - the paper's u = xyz (harmonic, f = 0) and a non-harmonic
//    u = sin(πx) sin(πy) sin(πz) (f = 3π² u, g = 0) on StructuredCube(n),
//    n = 4, 8, 16: the observed orders log2(e_n / e_2n) of the last
//    refinement must be 2 ± 0.2 in L2 and 1 ± 0.1 in the H1 seminorm, the
//    P1 rates for smooth solutions (the sine also at n = 32, where it is
//    closer to asymptotic);
//  - the same on CentredStructuredCube(n);
//  - the paper's Table 1 "Structured" row, printed for comparison (not
//    asserted: the paper does not say how its structured mesh was built):
//    StructuredCube(20) (9261 vertices, the nearest grid to 9009) and
//    CentredStructuredCube(16) (exactly 9009 vertices), with their quality
//    and the solve times of both linear solvers.
#include "odtFemTestUtilities.h"
#include "odtPoisson.h"
#include "odtQuality.h"
#include "odtStructuredCube.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

using namespace odt;
using namespace odt::fem;
using odt::fem::test::Check;

namespace
{

const double pi = 3.14159265358979323846;

PoissonProblem SineProblem()
{
  PoissonProblem p;
  p.u = [](const Vec3& x) { return std::sin(pi * x.x()) * std::sin(pi * x.y()) * std::sin(pi * x.z()); };
  p.gradU = [](const Vec3& x) {
    const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y()), sz = std::sin(pi * x.z());
    const double cx = std::cos(pi * x.x()), cy = std::cos(pi * x.y()), cz = std::cos(pi * x.z());
    return Vec3(pi * cx * sy * sz, pi * sx * cy * sz, pi * sx * sy * cz);
  };
  const std::function<double(const Vec3&)> u = p.u;
  p.f = [u](const Vec3& x) { return 3.0 * pi * pi * u(x); };
  p.g = [](const Vec3&) { return 0.0; }; // sin(±π) = 0 on every face
  return p;
}

/// Errors on makeMesh(n) for the given n (doubling), with the observed
/// orders; the bounds are checked on every refinement that ends at n >= 16.
void ConvergenceStudy(const char* problemName, const PoissonProblem& problem, const char* meshName,
  const std::function<TetMesh(int)>& makeMesh, const std::vector<int>& sizes)
{
  std::printf("-- %s on %s\n", problemName, meshName);
  std::printf("    n      h  vertices  unknowns      L2 error  order      H1 error  order    time (s)\n");
  double previousL2 = 0.0, previousH1 = 0.0;
  std::vector<std::array<double, 3>> checkedOrders; // n, L2 order, H1 order
  bool ok = true;
  for (int n : sizes)
  {
    const TetMesh mesh = makeMesh(n);
    const PoissonResult r = SolvePoisson(mesh, problem);
    if (!r.ok)
    {
      std::printf("   n=%d: %s\n", n, r.error.c_str());
      ok = false;
      break;
    }
    std::printf("  %3d  %.3f  %8zu  %8d  %.6e", n, 2.0 / n, mesh.points.size(), r.unknowns, r.l2Error);
    if (previousL2 > 0.0)
    {
      const double orderL2 = std::log2(previousL2 / r.l2Error);
      const double orderH1 = std::log2(previousH1 / r.h1Error);
      std::printf("  %5.3f  %.6e  %5.3f", orderL2, r.h1Error, orderH1);
      if (n >= 16)
      {
        checkedOrders.push_back({ static_cast<double>(n), orderL2, orderH1 });
      }
    }
    else
    {
      std::printf("      -  %.6e      -", r.h1Error);
    }
    std::printf("  %10.4f\n", r.seconds); // assembly + solve
    previousL2 = r.l2Error;
    previousH1 = r.h1Error;
  }
  Check(ok && !checkedOrders.empty(), "all solves succeed");
  for (const auto& [n, orderL2, orderH1] : checkedOrders)
  {
    std::printf("   refinement %d -> %d: L2 order %.3f, H1 order %.3f\n", static_cast<int>(n) / 2, static_cast<int>(n),
      orderL2, orderH1);
    Check(orderL2 >= 1.8 && orderL2 <= 2.2, "L2 order in [1.8, 2.2]");
    Check(orderH1 >= 0.9 && orderH1 <= 1.1, "H1 order in [0.9, 1.1]");
  }
}

void PaperRow(const char* meshName, const TetMesh& mesh, double meshSeconds)
{
  const QualitySummary quality = SummarizeQuality(mesh);
  PoissonOptions directOptions;
  directOptions.solver = LinearSolver::SimplicialLDLT;
  const PoissonResult direct = SolvePoisson(mesh, PaperProblem(), directOptions);
  PoissonOptions cgOptions;
  cgOptions.solver = LinearSolver::ConjugateGradient;
  const PoissonResult cg = SolvePoisson(mesh, PaperProblem(), cgOptions);
  std::printf("   %-27s %5zu vertices %6zu tets  rr %.3f  dihedral %6.2f..%6.2f  mesh %.3fs  L2 %.3e  H1 %.3e\n",
    meshName, mesh.points.size(), mesh.tets.size(), quality.meanRadiusRatio, quality.minDihedral,
    quality.maxDihedral, meshSeconds, direct.l2Error, direct.h1Error);
  std::printf("      LDLT: %d unknowns, assembly %.4fs + solve %.4fs = %.4fs, residual %.1e\n", direct.unknowns,
    direct.assemblySeconds, direct.solveSeconds, direct.seconds, direct.residual);
  std::printf("      CG+IC: %d iterations, assembly %.4fs + solve %.4fs = %.4fs, residual %.1e,"
              " |dL2| %.1e, |dH1| %.1e against LDLT\n",
    cg.iterations, cg.assemblySeconds, cg.solveSeconds, cg.seconds, cg.residual, std::abs(cg.l2Error - direct.l2Error),
    std::abs(cg.h1Error - direct.h1Error));
  Check(direct.ok && cg.ok, "both solvers succeed");
  Check(std::abs(cg.l2Error - direct.l2Error) < 1e-8 * direct.l2Error &&
      std::abs(cg.h1Error - direct.h1Error) < 1e-8 * direct.h1Error,
    "CG and LDLT give the same errors (to 1e-8 relative)");
}

template <class MeshFunction>
TetMesh Timed(MeshFunction make, double& seconds)
{
  const auto start = std::chrono::steady_clock::now();
  TetMesh mesh = make();
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return mesh;
}

} // namespace

int main()
{
  const auto kuhn = [](int n) { return StructuredCube(n); };
  const auto centred = [](int n) { return CentredStructuredCube(n); };
  // The sine has one wavelength across the cube, so n = 4 and 8 are still
  // pre-asymptotic for it (L2 order 1.38 from 4 to 8 on the Kuhn cube);
  // n = 32 shows the order settling at 2, and is cheap with CG.
  ConvergenceStudy("u = xyz (the paper's)", PaperProblem(), "StructuredCube(n)", kuhn, { 4, 8, 16 });
  ConvergenceStudy("u = sin(pi x) sin(pi y) sin(pi z)", SineProblem(), "StructuredCube(n)", kuhn, { 4, 8, 16, 32 });
  ConvergenceStudy("u = xyz (the paper's)", PaperProblem(), "CentredStructuredCube(n)", centred, { 4, 8, 16 });
  ConvergenceStudy(
    "u = sin(pi x) sin(pi y) sin(pi z)", SineProblem(), "CentredStructuredCube(n)", centred, { 4, 8, 16, 32 });

  std::printf("-- the paper's Table 1, u = xyz on (-1, 1)^3\n");
  std::printf("   paper \"Structured\"           9009 vertices              rr 0.596  dihedral  30.00.."
              "135.00  mesh 0.017s  L2 2.729e-03  H1 2.011e-01\n");
  std::printf("   paper \"Ours\"                 9009 vertices              rr 0.904  dihedral  15.13.."
              "152.31                L2 1.601e-03  H1 1.271e-01\n");
  double seconds = 0.0;
  const TetMesh kuhn20 = Timed([] { return StructuredCube(20); }, seconds);
  PaperRow("StructuredCube(20)", kuhn20, seconds);
  const TetMesh centred16 = Timed([] { return CentredStructuredCube(16); }, seconds);
  PaperRow("CentredStructuredCube(16)", centred16, seconds);

  std::printf("%d failure(s)\n", fem::test::Failures());
  return fem::test::Failures() == 0 ? 0 : 1;
}
