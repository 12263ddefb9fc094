// SPDX-License-Identifier: BSD-3-Clause
// Local ODT (Algorithm 1) end to end in the core, on the cube:
//  - accepted L-BFGS iterates never increase the energy;
//  - the gradient norm drops by the stated factor;
//  - the output is a valid mesh of the domain (positive volumes, the boundary
//    faces are the input triangles, the volume is the cube's, every input
//    vertex is kept at its exact position);
//  - the same seed gives the same mesh, another seed another mesh;
//  - 0 interior points gives the boundary's CDT; abort stops with a valid mesh.
// Plus the L-BFGS loop alone on the Rosenbrock function.
#include "odtLBFGS.h"
#include "odtMesher.h"
#include "odtQuality.h"
#include "odtTestShapes.h"

#include <cmath>
#include <cstdio>

using namespace odt;
using odt::test::Check;

namespace
{

class AbortAfter : public Visitor
{
public:
  explicit AbortAfter(int n)
    : Limit(n)
  {
  }
  void OnIteration(const IterationRecord&) override { ++this->Seen; }
  bool ShouldAbort() override { return this->Seen >= this->Limit; }
  int Seen = 0;

private:
  int Limit;
};

SurfaceMesh UnitCube(int n)
{
  // The mesher works in normalised coordinates: the cube [-0.5, 0.5]^3.
  return test::GridCube(n, -0.5, 0.5);
}

void CheckValid(const MesherResult& r, const SurfaceMesh& cube, const char* label)
{
  const test::MeshValidity v = test::CheckMesh(r.mesh, cube);
  std::printf("%s: %zu points, %zu tets, %d non-positive, volume %.15f\n", label, r.mesh.points.size(),
    r.mesh.tets.size(), v.nonPositiveTets, v.totalVolume);
  Check(!r.mesh.tets.empty() && v.nonPositiveTets == 0, "every tet has positive volume");
  Check(std::abs(v.totalVolume - 1.0) < 1e-9, "the tet volumes add up to the cube's (rel. 1e-9)");
  Check(v.boundaryMatches, "the boundary faces of the output are exactly the input triangles");
  Check(v.missingInputVertices == 0, "every input vertex is in the output, unmoved");
}

} // namespace

int main()
{
  // The L-BFGS loop on Rosenbrock (smooth, curved valley): must converge.
  {
    Objective rosenbrock = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
      g.resize(2);
      g[0] = -2 * (1 - x[0]) - 400 * x[0] * (x[1] - x[0] * x[0]);
      g[1] = 200 * (x[1] - x[0] * x[0]);
      return (1 - x[0]) * (1 - x[0]) + 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]);
    };
    Eigen::VectorXd x(2);
    x << -1.2, 1.0;
    LBFGSParameters p;
    p.gradientTolerance = 1e-8;
    p.initialStepLength = 0.1;
    p.maxIterations = 500;
    double last = 1e300;
    bool monotone = true;
    LBFGSOutcome o = MinimizeLBFGS(rosenbrock, x, p, [&](const LBFGSIterate& it) {
      monotone = monotone && it.energy <= last;
      last = it.energy;
      return true;
    });
    std::printf("rosenbrock: %s after %d iterations, x = (%.8f, %.8f)\n", ToString(o.reason), o.iterations, x[0],
      x[1]);
    Check(o.reason == StopReason::Converged && (x - Eigen::Vector2d(1, 1)).norm() < 1e-6,
      "L-BFGS converges to Rosenbrock's minimum");
    Check(monotone, "L-BFGS iterates never increase the energy on Rosenbrock");
  }

  const SurfaceMesh cube = UnitCube(6);
  UniformDensity uniform;
  MesherParameters params;
  params.optimizer = Optimizer::LBFGS;
  params.sliverPerturbation = false; // these measure the optimiser alone
  params.qualityImprovement = false;
  params.numberOfInteriorPoints = 400;
  params.maxIterations = 150;
  params.gradientTolerance = 1e-3;
  params.randomSeed = 7;
  MesherResult r;
  GenerateMesh(cube, uniform, params, r);
  Check(r.error.empty(), "the cube meshes without error");
  std::printf("cube: %d iterations, %d evaluations, %d memory resets, stop: %s, E %.6e -> %.6e, |g| %.3e -> %.3e\n",
    r.iterations, r.evaluations, r.memoryResets, ToString(r.stopReason), r.initialEnergy, r.energy,
    r.initialGradientNorm, r.finalGradientNorm);
  bool monotone = true;
  for (size_t i = 1; i < r.history.size(); ++i)
  {
    monotone = monotone && r.history[i].energy <= r.history[i - 1].energy;
  }
  Check(r.history.size() == static_cast<size_t>(r.iterations) + 1, "one history row per iteration (plus the start)");
  Check(monotone, "accepted L-BFGS iterates never increase the energy");
  // Random points have many slivers; the local minimum does not. The energy
  // gap from the random start is about a third on this cube (measured
  // 1.04e-2 -> 7.0e-3); a quarter is the floor asserted.
  Check(r.energy < 0.75 * r.initialEnergy, "the energy drops by a quarter or more from the random start");
  MesherParameters frozen = params;
  frozen.maxIterations = 0;
  MesherResult start;
  GenerateMesh(cube, uniform, frozen, start);
  const QualitySummary before = SummarizeQuality(start.mesh), after = SummarizeQuality(r.mesh);
  std::printf("mean radius ratio %.3f -> %.3f, min dihedral %.2f -> %.2f, slivers<10: %d -> %d\n",
    before.meanRadiusRatio, after.meanRadiusRatio, before.minDihedral, after.minDihedral, before.slivers10,
    after.slivers10);
  Check(after.meanRadiusRatio > 0.8 && after.meanRadiusRatio > before.meanRadiusRatio + 0.1,
    "optimisation lifts the mean radius ratio above 0.8");
  // From random points the gradient falls by orders of magnitude; 1/20 is a
  // floor that a broken gradient or line search cannot reach.
  Check(r.finalGradientNorm < r.initialGradientNorm / 20.0, "the gradient norm drops by a factor 20 or more");
  CheckValid(r, cube, "local ODT");

  // Determinism.
  MesherResult again, other;
  GenerateMesh(cube, uniform, params, again);
  MesherParameters otherSeed = params;
  otherSeed.randomSeed = 8;
  GenerateMesh(cube, uniform, otherSeed, other);
  Check(again.mesh.points == r.mesh.points && again.mesh.tets == r.mesh.tets, "the same seed gives the same mesh");
  Check(other.mesh.points != r.mesh.points, "another seed gives another mesh");

  // No interior points: the boundary's constrained Delaunay tetrahedralisation.
  MesherParameters none = params;
  none.numberOfInteriorPoints = 0;
  MesherResult cdt;
  GenerateMesh(cube, uniform, none, cdt);
  Check(cdt.error.empty() && cdt.mesh.points.size() == cube.points.size() + cdt.steinerPoints,
    "0 interior points gives the boundary's CDT");
  CheckValid(cdt, cube, "boundary CDT");

  // Abort after 3 iterations: a valid, unfinished mesh.
  AbortAfter abort(3);
  MesherResult aborted;
  GenerateMesh(cube, uniform, params, aborted, &abort);
  Check(aborted.error.empty() && aborted.stopReason == StopReason::Aborted && aborted.iterations <= 3,
    "abort stops the optimisation within one iteration");
  CheckValid(aborted, cube, "aborted");

  // Bad parameters are refused, not run.
  MesherParameters bad = params;
  bad.numberOfInteriorPoints = -1;
  MesherResult refused;
  GenerateMesh(cube, uniform, bad, refused);
  Check(!refused.error.empty() && refused.mesh.tets.empty(), "negative point count is refused with a message");
  return odt::test::Failures() == 0 ? 0 : 1;
}
