// SPDX-License-Identifier: BSD-3-Clause
#include "odtBoundaryGuard.h"

#include "odtGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace odt
{

BoundaryGuard::BoundaryGuard(const SurfaceMesh& boundary, double relativeMargin)
  : Boundary(boundary)
{
  Vec3 lo = boundary.points.front(), hi = boundary.points.front();
  for (const Vec3& p : boundary.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double edge = 0.0;
  for (const Triangle& t : boundary.triangles)
  {
    edge += (boundary.points[t[0]] - boundary.points[t[1]]).norm();
  }
  edge /= std::max<size_t>(1, boundary.triangles.size());
  this->MaximumMargin = relativeMargin * edge;
  this->Margins.assign(boundary.triangles.size(), this->MaximumMargin);
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  // About one cell per mean edge, at most 128 per axis.
  this->CellSize = std::max(edge, extent / 128.0);
  this->Origin = lo - Vec3::Constant(0.5 * this->CellSize);
  for (int k = 0; k < 3; ++k)
  {
    this->Dims[k] = static_cast<int>((hi[k] - this->Origin[k]) / this->CellSize) + 2;
  }
  const size_t cells = static_cast<size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  std::vector<std::pair<int, int>> entries; // (cell, triangle)
  for (size_t t = 0; t < boundary.triangles.size(); ++t)
  {
    const Triangle& T = boundary.triangles[t];
    Vec3 tlo = boundary.points[T[0]], thi = tlo;
    for (int v : T)
    {
      tlo = tlo.cwiseMin(boundary.points[v]);
      thi = thi.cwiseMax(boundary.points[v]);
    }
    int a[3], b[3];
    this->CellOf(tlo, a);
    this->CellOf(thi, b);
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i)
          entries.emplace_back(this->CellIndex(i, j, k), static_cast<int>(t));
  }
  std::sort(entries.begin(), entries.end());
  this->CellStart.assign(cells + 1, 0);
  for (const auto& e : entries)
  {
    ++this->CellStart[e.first + 1];
  }
  for (size_t c = 0; c < cells; ++c)
  {
    this->CellStart[c + 1] += this->CellStart[c];
  }
  this->CellTriangles.resize(entries.size());
  for (size_t e = 0; e < entries.size(); ++e)
  {
    this->CellTriangles[e] = entries[e].second;
  }
}

void BoundaryGuard::CellOf(const Vec3& p, int c[3]) const
{
  for (int k = 0; k < 3; ++k)
  {
    const double f = std::floor((p[k] - this->Origin[k]) / this->CellSize);
    c[k] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(this->Dims[k] - 1)));
  }
}

double BoundaryGuard::FirstCrossing(const Vec3& from, const Vec3& to) const
{
  const Vec3 d = to - from;
  double first = 1.0;
  bool crossed = false;
  this->ForEachTriangleNear(from.cwiseMin(to), from.cwiseMax(to), [&](int index) {
    const Triangle& T = this->Boundary.triangles[index];
    const Vec3& p0 = this->Boundary.points[T[0]];
    // Moller-Trumbore, with the triangle's edges closed so that a segment
    // through an edge is caught by both neighbours.
    const Vec3 e1 = this->Boundary.points[T[1]] - p0, e2 = this->Boundary.points[T[2]] - p0;
    const Vec3 pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) <= 1e-300)
    {
      return;
    }
    const Vec3 tv = from - p0;
    const double u = tv.dot(pv) / det;
    if (u < 0.0 || u > 1.0)
    {
      return;
    }
    const Vec3 qv = tv.cross(e1);
    const double v = d.dot(qv) / det;
    if (v < 0.0 || u + v > 1.0)
    {
      return;
    }
    const double t = e2.dot(qv) / det;
    if (t >= 0.0 && t <= first)
    {
      first = t;
      crossed = true;
    }
  });
  return crossed ? first : 1.0;
}

double BoundaryGuard::DistanceToBoundary(const Vec3& p, double within) const
{
  double best2 = within * within;
  this->ForEachTriangleNear(p - Vec3::Constant(within), p + Vec3::Constant(within), [&](int index) {
    const Triangle& T = this->Boundary.triangles[index];
    const Vec3 q =
      ClosestPointOnTriangle(p, this->Boundary.points[T[0]], this->Boundary.points[T[1]], this->Boundary.points[T[2]]);
    best2 = std::min(best2, (q - p).squaredNorm());
  });
  return std::sqrt(best2);
}

double BoundaryGuard::RelativeClearance(const Vec3& p) const
{
  double best = 1.0;
  const Vec3 reach = Vec3::Constant(this->MaximumMargin);
  this->ForEachTriangleNear(p - reach, p + reach, [&](int index) {
    const Triangle& T = this->Boundary.triangles[index];
    const Vec3 q =
      ClosestPointOnTriangle(p, this->Boundary.points[T[0]], this->Boundary.points[T[1]], this->Boundary.points[T[2]]);
    best = std::min(best, (q - p).norm() / this->Margins[index]);
  });
  return best;
}

Vec3 BoundaryGuard::ProjectMove(const Vec3& from, const Vec3& to) const
{
  const double t = this->FirstCrossing(from, to);
  const double start = t < 1.0 ? 0.5 * t : 1.0;
  const double clearance = this->RelativeClearance(from);
  double s = start;
  for (int attempt = 0; attempt < 8; ++attempt, s *= 0.5)
  {
    const Vec3 candidate = from + s * (to - from);
    if (this->RelativeClearance(candidate) >= clearance)
    {
      return candidate;
    }
  }
  return from;
}

void BoundaryGuard::LimitMarginsByThickness(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets)
{
  // Boundary triangles by their sorted vertex triple.
  using Key = std::array<int, 3>;
  std::vector<std::pair<Key, int>> keys(this->Boundary.triangles.size());
  for (size_t t = 0; t < keys.size(); ++t)
  {
    Key k = this->Boundary.triangles[t];
    std::sort(k.begin(), k.end());
    keys[t] = { k, static_cast<int>(t) };
  }
  std::sort(keys.begin(), keys.end());
  const int nb = static_cast<int>(this->Boundary.points.size());
  for (const Tetrahedron& tet : tets)
  {
    for (int opposite = 0; opposite < 4; ++opposite)
    {
      Key k = { tet[(opposite + 1) % 4], tet[(opposite + 2) % 4], tet[(opposite + 3) % 4] };
      if (k[0] >= nb || k[1] >= nb || k[2] >= nb)
      {
        continue; // a face with a Steiner point is not a boundary triangle
      }
      std::sort(k.begin(), k.end());
      const auto found = std::lower_bound(
        keys.begin(), keys.end(), std::make_pair(k, -1), [](const auto& a, const auto& b) { return a.first < b.first; });
      if (found == keys.end() || found->first != k)
      {
        continue;
      }
      const Vec3 &a = points[k[0]], &b = points[k[1]], &c = points[k[2]];
      const Vec3 n = (b - a).cross(c - a);
      const double area2 = n.norm();
      if (!(area2 > 0.0))
      {
        continue;
      }
      const double height = std::abs((points[tet[opposite]] - a).dot(n)) / area2;
      double& margin = this->Margins[found->second];
      margin = std::min(margin, std::max(ThicknessFraction * height, std::numeric_limits<double>::min()));
    }
  }
}

int BoundaryGuard::Project(const Eigen::VectorXd& from, Eigen::VectorXd& to) const
{
  int shortened = 0;
  const Eigen::Index n = to.size() / 3;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const Vec3 a = from.segment<3>(3 * i), b = to.segment<3>(3 * i);
    if (a == b)
    {
      continue;
    }
    const Vec3 c = this->ProjectMove(a, b);
    if (c != b)
    {
      to.segment<3>(3 * i) = c;
      ++shortened;
    }
  }
  return shortened;
}

} // namespace odt
