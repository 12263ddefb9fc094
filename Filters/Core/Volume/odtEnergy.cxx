// SPDX-License-Identifier: BSD-3-Clause
#include "odtEnergy.h"

#include "odtThreads.h"

#include <algorithm>
#include <limits>

namespace odt
{

namespace
{
/// Free points per chunk of the density evaluation.
constexpr int DensityGrain = 512;
} // namespace

ODTEnergy::ODTEnergy(const std::vector<Vec3>& boundaryPoints, Triangulator& triangulator, const DensityField& density)
  : BoundaryPoints(boundaryPoints)
  , Tri(triangulator)
  , Rho(density)
{
  this->BoundaryDensity.reserve(boundaryPoints.size());
  for (const Vec3& p : boundaryPoints)
  {
    this->BoundaryDensity.push_back(density.Evaluate(p));
  }
}

Eigen::VectorXd ODTEnergy::Pack(const std::vector<Vec3>& freePoints)
{
  Eigen::VectorXd x(3 * freePoints.size());
  for (size_t i = 0; i < freePoints.size(); ++i)
  {
    x.segment<3>(3 * i) = freePoints[i];
  }
  return x;
}

std::vector<Vec3> ODTEnergy::Unpack(const Eigen::VectorXd& x)
{
  std::vector<Vec3> points(x.size() / 3);
  for (size_t i = 0; i < points.size(); ++i)
  {
    points[i] = x.segment<3>(3 * i);
  }
  return points;
}

double ODTEnergy::operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad)
{
  ++this->Evaluations;
  const size_t nb = this->BoundaryPoints.size();
  const size_t nf = x.size() / 3;
  grad.setZero(x.size());

  this->Points = this->BoundaryPoints;
  this->Points.reserve(nb + nf);
  this->Density = this->BoundaryDensity;
  for (size_t i = 0; i < nf; ++i)
  {
    const Vec3 p = x.segment<3>(3 * i);
    if (!p.allFinite())
    {
      this->Tets.clear();
      this->Last = TriangulationResult();
      this->Last.status = TriangulationStatus::PointRejected;
      this->Last.message = "non-finite coordinates";
      return std::numeric_limits<double>::infinity();
    }
    this->Points.push_back(p);
  }
  // ρ at the free points on the threads (a graded density's cubic spline was
  // a quarter of a run on one); each value is independent of the others.
  this->Density.resize(nb + nf);
  ParallelFor(this->Pool, static_cast<int>(nf), DensityGrain, [&](int begin, int end) {
    for (int i = begin; i < end; ++i)
    {
      this->Density[nb + i] = this->Rho.Evaluate(this->Points[nb + i]);
    }
  });

  this->Last = this->Tri.Triangulate(this->Points);
  if (this->Last.status != TriangulationStatus::Ok)
  {
    this->Tets.clear();
    return std::numeric_limits<double>::infinity();
  }
  this->Tets.swap(this->Last.tets); // GetLastTriangulation() keeps status, message and Steiner points
  // The previous evaluation's tets, now in Last, are released here rather
  // than at the next call's assignment: otherwise three copies of the tets
  // (these, the mesh's own, the next result's) are alive at once during
  // the next triangulation (50 MB at 3 million tets).
  std::vector<Tetrahedron>().swap(this->Last.tets);
  // Steiner points TetGen added are fixed for this evaluation (not variables
  // yet); the driver turns them into free vertices between L-BFGS runs.
  for (const Vec3& s : this->Last.steinerPoints)
  {
    this->Points.push_back(s);
    this->Density.push_back(this->Rho.Evaluate(s));
  }

  const double energy = MeshEnergy(this->Points, this->Tets, this->Density, &this->Gradient, this->Pool);
  for (size_t i = 0; i < nf; ++i)
  {
    grad.segment<3>(3 * i) = this->Gradient[nb + i];
  }
  return energy;
}

} // namespace odt
