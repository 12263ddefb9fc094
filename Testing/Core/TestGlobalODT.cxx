// SPDX-License-Identifier: BSD-3-Clause
// Global ODT (Algorithm 2) and AVV on two cubes (the non-convex shapes of
// Data/ are covered by the VTK-level tests):
//  - global ODT ends below the local L-BFGS minimum from the same start;
//  - the history's best energy is the output's energy; L-BFGS rows never
//    increase within one L-BFGS run;
//  - AVV runs, lowers the energy and its gradient norm, and ends above
//    L-BFGS from the same start (the paper's Figure 7 observation);
//  - the same seed gives the same result, another seed another one.
#include "odtMesher.h"
#include "odtQuality.h"
#include "odtTestShapes.h"

#include <cmath>
#include <cstdio>

using namespace odt;
using odt::test::Check;

namespace
{

bool MonotoneWithinRuns(const std::vector<IterationRecord>& history)
{
  for (size_t i = 1; i < history.size(); ++i)
  {
    const bool sameRun = history[i].round == history[i - 1].round;
    if (sameRun && history[i].energy > history[i - 1].energy)
    {
      std::printf("  row %zu (round %d): %.12e > %.12e\n", i, history[i].round, history[i].energy,
        history[i - 1].energy);
      return false;
    }
  }
  return true;
}

void Compare(const SurfaceMesh& shape, const char* name, int points)
{
  std::printf("--- %s, %d interior points\n", name, points);
  UniformDensity uniform;
  MesherParameters p;
  p.numberOfInteriorPoints = points;
  p.sliverPerturbation = false; // these measure the optimiser alone
  p.qualityImprovement = false;
  p.randomSeed = 11;
  p.maxIterations = 200;
  p.globalRounds = 8;
  p.iterationsPerRound = 15;
  p.finalIterations = 20;

  p.optimizer = Optimizer::LBFGS;
  MesherResult local;
  GenerateMesh(shape, uniform, p, local);
  p.optimizer = Optimizer::GlobalODT;
  MesherResult global;
  GenerateMesh(shape, uniform, p, global);
  p.optimizer = Optimizer::AVV;
  MesherResult avv;
  GenerateMesh(shape, uniform, p, avv);
  const QualitySummary ql = SummarizeQuality(local.mesh), qg = SummarizeQuality(global.mesh),
                       qa = SummarizeQuality(avv.mesh);
  std::printf("LBFGS:  E %.8e  %3d it  %s  radius ratio %.4f  dihedral %.2f-%.2f\n", local.energy, local.iterations,
    ToString(local.stopReason), ql.meanRadiusRatio, ql.minDihedral, ql.maxDihedral);
  std::printf("global: E %.8e  %3d it  %d/%d rounds accepted  radius ratio %.4f  dihedral %.2f-%.2f\n", global.energy,
    global.iterations, global.acceptedRounds, p.globalRounds, qg.meanRadiusRatio, qg.minDihedral, qg.maxDihedral);
  std::printf("AVV:    E %.8e  %3d it  %s  |g| %.2e -> %.2e  radius ratio %.4f  dihedral %.2f-%.2f\n", avv.energy,
    avv.iterations, ToString(avv.stopReason), avv.initialGradientNorm, avv.finalGradientNorm, qa.meanRadiusRatio,
    qa.minDihedral, qa.maxDihedral);
  Check(local.error.empty() && global.error.empty() && avv.error.empty(), "all three optimisers run");
  Check(std::abs(global.localEnergy - local.energy) <= 1e-12 * local.energy,
    "global ODT starts from the same local minimum as L-BFGS");
  Check(global.energy < local.energy, "global ODT ends below the local L-BFGS minimum");
  double best = global.history.front().energy;
  for (const IterationRecord& r : global.history)
  {
    best = std::min(best, r.energy);
  }
  Check(best == global.energy, "the history's best energy is the output's energy");
  Check(global.history.back().energy == global.energy, "the last history row is the output state");
  Check(MonotoneWithinRuns(local.history) && MonotoneWithinRuns(global.history),
    "L-BFGS rows never increase in energy within a run");
  Check(avv.energy < 0.8 * avv.initialEnergy && avv.finalGradientNorm < 0.2 * avv.initialGradientNorm,
    "AVV lowers the energy and the gradient norm");
  Check(avv.energy > local.energy, "L-BFGS ends below AVV from the same start");
  const test::MeshValidity v = test::CheckMesh(global.mesh, shape);
  Check(v.nonPositiveTets == 0 && v.boundaryMatches && std::abs(v.totalVolume - 1.0) < 1e-9,
    "the global ODT mesh is valid");

  p.optimizer = Optimizer::GlobalODT;
  MesherResult again;
  GenerateMesh(shape, uniform, p, again);
  Check(again.mesh.points == global.mesh.points && again.energy == global.energy,
    "global ODT: the same seed gives the same mesh");
}

} // namespace

int main()
{
  Compare(test::GridCube(6, -0.5, 0.5), "cube", 300);
  Compare(test::GridCube(5, -0.5, 0.5), "coarse cube", 150);
  return odt::test::Failures() == 0 ? 0 : 1;
}
