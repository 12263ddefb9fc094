// SPDX-License-Identifier: BSD-3-Clause
#include "odtMeshEnergy.h"

#include "odtGeometry.h"

namespace odt
{

double MeshEnergy(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const std::vector<double>& density, std::vector<Vec3>* gradient)
{
  if (gradient)
  {
    gradient->assign(points.size(), Vec3::Zero());
  }
  double energy = 0.0;
  for (const Tetrahedron& t : tets)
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
    energy += volume * edgeTerm / 120.0;
    if (gradient)
    {
      // |τ|(x_i − c) = |τ|(x_i − x0) − |τ|(c − x0): both terms relative to x0.
      const Vec3 weightedCentre = WeightedCircumcentreOffset(*x[0], *x[1], *x[2], *x[3]);
      for (int i = 0; i < 4; ++i)
      {
        const Vec3 weighted = volume * (*x[i] - *x[0]) - weightedCentre;
        (*gradient)[t[i]] += (sum + rho[i]) / 10.0 * weighted;
      }
    }
  }
  return energy;
}

} // namespace odt
