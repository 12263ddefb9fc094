// SPDX-License-Identifier: BSD-3-Clause
#include "odtBoundaryGuard.h"

#include "odtGeometry.h"
#include "odtThreads.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace odt
{

BoundaryGuard::BoundaryGuard(const SurfaceMesh& boundary, double relativeMargin, bool limitByThickness)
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
  this->Planes.reserve(boundary.triangles.size());
  for (const Triangle& t : boundary.triangles)
  {
    const Vec3& a = boundary.points[t[0]];
    const Vec3 n = (boundary.points[t[1]] - a).cross(boundary.points[t[2]] - a);
    const double length = n.norm();
    // A degenerate triangle gets no plane (the zero normal never rejects).
    const Vec3 unit = length > 0.0 ? Vec3(n / length) : Vec3::Zero();
    this->Planes.push_back({ unit, unit.dot(a) });
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  // About one cell per mean edge, at most 128 per axis.
  const double cellSize = std::max(edge, extent / 128.0);
  const Vec3 origin = lo - Vec3::Constant(0.5 * cellSize);
  std::array<int, 3> dims;
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = static_cast<int>((hi[k] - origin[k]) / cellSize) + 2;
  }
  this->Grid = TriangleGrid(boundary.points, boundary.triangles, origin, cellSize, dims);
  if (limitByThickness)
  {
    this->LimitMarginsByThickness();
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

bool BoundaryGuard::AllClear(const std::vector<Vec3>& points, int first, double clearance) const
{
  for (std::size_t i = static_cast<std::size_t>(std::max(0, first)); i < points.size(); ++i)
  {
    if (this->DistanceToBoundary(points[i], clearance) < clearance)
    {
      return false;
    }
  }
  return true;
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
    // At least its plane's distance from the triangle: from MaximumMargin
    // on (≥ every margin), the ratio is ≥ 1 and changes nothing. The
    // plane's rounding is covered by PlaneSlack.
    const Plane& plane = this->Planes[index];
    if (std::abs(plane.normal.dot(p) - plane.offset) >= PlaneSlack * this->MaximumMargin)
    {
      return;
    }
    const Triangle& T = this->Boundary.triangles[index];
    const Vec3 q =
      ClosestPointOnTriangle(p, this->Boundary.points[T[0]], this->Boundary.points[T[1]], this->Boundary.points[T[2]]);
    best = std::min(best, (q - p).norm() / this->Margins[index]);
  });
  return best;
}

Vec3 BoundaryGuard::ProjectMove(const Vec3& from, const Vec3& to) const
{
  // Most moves are far from the boundary: no triangle near the segment or
  // within a margin of it means no crossing and full clearance at both ends,
  // so the move stands (the same answer as the queries below, in one look).
  const Vec3 reach = Vec3::Constant(this->MaximumMargin);
  if (!this->Grid.AnyInBox(from.cwiseMin(to) - reach, from.cwiseMax(to) + reach))
  {
    return to;
  }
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

void BoundaryGuard::LimitMarginsByThickness()
{
  // Only thicknesses below MaximumMargin / ThicknessFraction lower a
  // margin: the ray from each triangle's centroid along its inward normal
  // is traced that far, no farther (a few grid cells).
  const double reach = this->MaximumMargin / ThicknessFraction;
  for (size_t t = 0; t < this->Boundary.triangles.size(); ++t)
  {
    const Triangle& T = this->Boundary.triangles[t];
    const Vec3 &a = this->Boundary.points[T[0]], &b = this->Boundary.points[T[1]], &c = this->Boundary.points[T[2]];
    const Vec3 n = (b - a).cross(c - a);
    if (!(n.norm() > 0.0))
    {
      continue;
    }
    const Vec3 inward = -n.normalized();
    const Vec3 centroid = (a + b + c) / 3.0;
    // Start just inside, so that the triangle itself is not hit.
    constexpr double StartOffset = 1e-9;
    const Vec3 from = centroid + StartOffset * reach * inward, to = centroid + reach * inward;
    const double hit = this->FirstCrossing(from, to);
    if (hit < 1.0)
    {
      const double thickness = (StartOffset + hit * (1.0 - StartOffset)) * reach;
      this->Margins[t] = std::min(this->Margins[t], std::max(ThicknessFraction * thickness, MinimumMarginFloor));
    }
  }
}

int BoundaryGuard::Project(const Eigen::VectorXd& from, Eigen::VectorXd& to, ThreadPool* pool) const
{
  // Each move is projected on its own: the result does not depend on the
  // threads; the count is a sum of per-chunk counts.
  const int n = static_cast<int>(to.size() / 3);
  const int chunks = (n + ProjectGrain - 1) / ProjectGrain;
  std::vector<int> shortened(static_cast<size_t>(std::max(chunks, 0)), 0);
  ParallelFor(pool, n, ProjectGrain, [&](int begin, int end) {
    int& count = shortened[static_cast<size_t>(begin / ProjectGrain)];
    for (int i = begin; i < end; ++i)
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
        ++count;
      }
    }
  });
  int total = 0;
  for (int count : shortened)
  {
    total += count;
  }
  return total;
}

} // namespace odt
