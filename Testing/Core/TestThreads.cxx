// SPDX-License-Identifier: BSD-3-Clause
// Threads change the speed, not the result:
//  - ParallelFor covers every item once, in chunks that do not depend on the
//    number of threads;
//  - the energy and gradient of a mesh are the same to the last bit on 1, 2
//    and 3 threads;
//  - global ODT with sliver perturbation, on the cube and on the graded
//    cube, gives the same mesh (points, tets) and the same history (energy,
//    gradient norm, connectivity changes) on 1 and 2 threads.
#include "odtEnergy.h"
#include "odtMesher.h"
#include "odtTestShapes.h"
#include "odtThreads.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>

using namespace odt;
using odt::test::Check;

namespace
{

/// A density with grading (the Figure 8 shape), to exercise the weights.
class Peak : public DensityField
{
public:
  double Evaluate(const Vec3& p) const override { return 0.05 + std::exp(-20.0 * p.squaredNorm()); }
  double UpperBound() const override { return 1.05; }
};

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool SameRun(const MesherResult& a, const MesherResult& b, const char* label)
{
  bool same = a.error.empty() && b.error.empty() && a.mesh.points.size() == b.mesh.points.size() &&
    a.mesh.tets == b.mesh.tets && a.history.size() == b.history.size() && SameBits(a.energy, b.energy);
  for (size_t i = 0; same && i < a.mesh.points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      same = same && SameBits(a.mesh.points[i][k], b.mesh.points[i][k]);
    }
  }
  for (size_t i = 0; same && i < a.history.size(); ++i)
  {
    same = SameBits(a.history[i].energy, b.history[i].energy) &&
      SameBits(a.history[i].gradientNorm, b.history[i].gradientNorm) &&
      a.history[i].connectivityChanges == b.history[i].connectivityChanges &&
      a.history[i].accepted == b.history[i].accepted;
  }
  std::printf("%s: %zu points, %zu tets, %zu history rows, energy %.17g vs %.17g; %.2f s (slivers %.2f s, %d "
              "rounds, %d left) vs %.2f s\n",
    label, a.mesh.points.size(), a.mesh.tets.size(), a.history.size(), a.energy, b.energy, a.seconds,
    a.sliverSeconds, a.sliverRounds, a.slivers, b.seconds);
  return same;
}

} // namespace

int main()
{
  // Reduced (the sanitizer tier): fewer points and iterations, both
  // densities and every comparison.
  const bool reduced = test::Reduced();
  if (reduced)
  {
    std::printf("reduced (ODT_TEST_REDUCED): energy on 1000 of 3000 points; whole runs with 500 of 2000 points, "
                "20 of 60 iterations, 2 of 4 global rounds\n");
  }
  {
    ThreadPool pool(3);
    std::vector<std::atomic<int>> seen(10007);
    ParallelFor(&pool, 10007, 100, [&](int begin, int end) {
      for (int i = begin; i < end; ++i)
      {
        ++seen[i];
      }
    });
    bool once = true;
    for (const auto& s : seen)
    {
      once = once && s == 1;
    }
    Check(pool.GetNumberOfThreads() == 3 && once, "ParallelFor on 3 threads visits every item exactly once");
  }

  // The energy of one mesh on 1, 2, 3 threads.
  {
    const SurfaceMesh cube = test::GridCube(4, -0.5, 0.5);
    MesherParameters p;
    p.numberOfInteriorPoints = reduced ? 1000 : 3000;
    p.optimizer = Optimizer::LBFGS;
    p.maxIterations = 5;
    p.sliverPerturbation = false;
    // Reduced: this mesh is only the input of the energy; its improvement
    // (5 iterations leave thousands of bad tets) took 75 s under ASan. The
    // whole runs below keep it.
    p.qualityImprovement = !reduced;
    p.numberOfThreads = 1;
    Peak peak;
    MesherResult r;
    GenerateMesh(cube, peak, p, r);
    std::vector<Vec3> g1, g2, g3;
    ThreadPool two(2), three(3);
    const double e1 = MeshEnergy(r.mesh.points, r.mesh.tets, r.density, &g1, nullptr);
    const double e2 = MeshEnergy(r.mesh.points, r.mesh.tets, r.density, &g2, &two);
    const double e3 = MeshEnergy(r.mesh.points, r.mesh.tets, r.density, &g3, &three);
    bool same = SameBits(e1, e2) && SameBits(e1, e3) && g1.size() == g2.size() && g1.size() == g3.size();
    for (size_t i = 0; same && i < g1.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        same = SameBits(g1[i][k], g2[i][k]) && SameBits(g1[i][k], g3[i][k]);
      }
    }
    std::printf("energy of %zu tets: %.17g (1 thread), %.17g (2), %.17g (3)\n", r.mesh.tets.size(), e1, e2, e3);
    Check(same, "energy and gradient are bit-identical on 1, 2 and 3 threads");
  }

  // Whole runs (a boundary about as fine as the interior).
  const SurfaceMesh cube = test::GridCube(8, -0.5, 0.5);
  UniformDensity uniform;
  Peak peak;
  for (const DensityField* density : { static_cast<const DensityField*>(&uniform), static_cast<const DensityField*>(&peak) })
  {
    MesherParameters p;
    p.numberOfInteriorPoints = reduced ? 500 : 2000;
    p.optimizer = Optimizer::GlobalODT;
    p.randomSeed = 5;
    p.maxIterations = reduced ? 20 : 60;
    p.globalRounds = reduced ? 2 : 4;
    p.iterationsPerRound = reduced ? 5 : 10;
    p.finalIterations = reduced ? 5 : 10;
    p.sliverPerturbation = true;
    MesherResult one, two;
    p.numberOfThreads = 1;
    GenerateMesh(cube, *density, p, one);
    p.numberOfThreads = 2;
    GenerateMesh(cube, *density, p, two);
    const char* label = density == &uniform ? "cube, global ODT + slivers" : "graded cube, global ODT + slivers";
    Check(SameRun(one, two, label), (std::string(label) + ": the same mesh and history on 1 and 2 threads").c_str());
  }
  return odt::test::Failures() == 0 ? 0 : 1;
}
