// SPDX-License-Identifier: BSD-3-Clause
#include "odtMeshEnergy.h"

#include "odtGeometry.h"
#include "odtThreads.h"

#include <algorithm>

namespace odt
{

namespace
{
/// Tets per chunk of the parallel loop (fixed: results do not depend on the
/// number of threads).
constexpr int EnergyGrain = 2048;
/// Chunks per thread computed before they are summed (bounds the buffer).
constexpr int EnergyChunksPerWave = 8;

struct TetTerms
{
  double energy;
  Vec3 gradient[4];
};

void ComputeTerms(const std::vector<Vec3>& points, const Tetrahedron& t, const std::vector<double>& density,
  bool withGradient, TetTerms& terms)
{
  const Vec3* x[4] = { &points[t[0]], &points[t[1]], &points[t[2]], &points[t[3]] };
  const double rho[4] = { density[t[0]], density[t[1]], density[t[2]], density[t[3]] };
  const double sum = rho[0] + rho[1] + rho[2] + rho[3];
  const double volume = SignedVolume(*x[0], *x[1], *x[2], *x[3]);
  double edgeTerm = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      edgeTerm += (*x[i] - *x[j]).squaredNorm() * (sum + rho[i] + rho[j]);
    }
  }
  terms.energy = volume * edgeTerm / 120.0;
  if (withGradient)
  {
    // |τ|(x_i − c) = |τ|(x_i − x0) − |τ|(c − x0): both terms relative to x0.
    const Vec3 weightedCentre = WeightedCircumcentreOffset(*x[0], *x[1], *x[2], *x[3]);
    for (int i = 0; i < 4; ++i)
    {
      const Vec3 weighted = volume * (*x[i] - *x[0]) - weightedCentre;
      terms.gradient[i] = (sum + rho[i]) / 10.0 * weighted;
    }
  }
}
} // namespace

double MeshEnergy(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const std::vector<double>& density, std::vector<Vec3>* gradient, ThreadPool* pool)
{
  if (gradient)
  {
    gradient->assign(points.size(), Vec3::Zero());
  }
  // The terms of each tet in parallel, then their sum in tet order, on one
  // thread: the same sum (to the last bit) for any number of threads.
  const int n = static_cast<int>(tets.size());
  const int threads = pool ? pool->GetNumberOfThreads() : 1;
  const int wave = EnergyGrain * EnergyChunksPerWave * threads;
  std::vector<TetTerms> terms(static_cast<size_t>(std::min(n, wave)));
  double energy = 0.0;
  for (int start = 0; start < n; start += wave)
  {
    const int count = std::min(wave, n - start);
    ParallelFor(pool, count, EnergyGrain, [&](int begin, int end) {
      for (int i = begin; i < end; ++i)
      {
        ComputeTerms(points, tets[start + i], density, gradient != nullptr, terms[i]);
      }
    });
    for (int i = 0; i < count; ++i)
    {
      energy += terms[i].energy;
      if (gradient)
      {
        const Tetrahedron& t = tets[start + i];
        for (int k = 0; k < 4; ++k)
        {
          (*gradient)[t[k]] += terms[i].gradient[k];
        }
      }
    }
  }
  return energy;
}

} // namespace odt
