// SPDX-License-Identifier: BSD-3-Clause
#include "odtSurfaceComponents.h"

#include "odtConstants.h"
#include "odtGeometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace odt
{
namespace
{

using Box3 = Eigen::AlignedBox3d;

/// Triangles tried as the start of the inner-point ray, the largest of the
/// component: more candidates give a point farther from the surface on
/// shapes whose largest triangles face a close wall.
constexpr int kInnerPointCandidates = 8;

int FindRoot(std::vector<int>& parent, int x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// Solid angle subtended by triangle abc (relative to the viewpoint), signed
/// by its orientation (Van Oosterom & Strackee 1983).
double SolidAngle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double la = a.norm();
  const double lb = b.norm();
  const double lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

/// Parameter t >= 0 of the hit of the ray origin + t·direction with the
/// closed triangle abc (Möller-Trumbore), or infinity. The triangle's edges
/// are closed with a relative slack, so a ray through a shared edge hits
/// both neighbours rather than slipping between them.
double RayHit(const Vec3& origin, const Vec3& direction, const Vec3& a, const Vec3& b, const Vec3& c)
{
  constexpr double kEdgeSlack = 1e-12;
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 pv = direction.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) <= 1e-300)
  {
    return std::numeric_limits<double>::infinity();
  }
  const Vec3 tv = origin - a;
  const double u = tv.dot(pv) / det;
  if (u < -kEdgeSlack || u > 1.0 + kEdgeSlack)
  {
    return std::numeric_limits<double>::infinity();
  }
  const Vec3 qv = tv.cross(e1);
  const double v = direction.dot(qv) / det;
  if (v < -kEdgeSlack || u + v > 1.0 + kEdgeSlack)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double t = e2.dot(qv) / det;
  return t >= 0.0 ? t : std::numeric_limits<double>::infinity();
}

/// Whether the ray can meet the box (slab test).
bool RayMeetsBox(const Vec3& origin, const Vec3& direction, const Box3& box)
{
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    if (direction[k] == 0.0)
    {
      if (origin[k] < box.min()[k] || origin[k] > box.max()[k])
      {
        return false;
      }
      continue;
    }
    double t0 = (box.min()[k] - origin[k]) / direction[k];
    double t1 = (box.max()[k] - origin[k]) / direction[k];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi)
    {
      return false;
    }
  }
  return true;
}

/// The triangles of the surface with their boxes, for the inner-point search.
struct TriangleBoxes
{
  explicit TriangleBoxes(const SurfaceMesh& surface)
    : Surface(surface)
    , Boxes(surface.triangles.size())
  {
    for (std::size_t t = 0; t < surface.triangles.size(); ++t)
    {
      for (const int v : surface.triangles[t])
      {
        this->Boxes[t].extend(surface.points[v]);
      }
    }
  }

  /// First hit along the ray from a point of triangle `from`, other than `from` itself.
  double FirstHit(const Vec3& origin, const Vec3& direction, int from) const
  {
    double first = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < this->Boxes.size(); ++t)
    {
      if (static_cast<int>(t) == from || !RayMeetsBox(origin, direction, this->Boxes[t]))
      {
        continue;
      }
      const Triangle& T = this->Surface.triangles[t];
      first = std::min(first,
        RayHit(origin, direction, this->Surface.points[T[0]], this->Surface.points[T[1]], this->Surface.points[T[2]]));
    }
    return first;
  }

  /// Distance from p to the nearest triangle.
  double Distance(const Vec3& p) const
  {
    double best2 = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < this->Boxes.size(); ++t)
    {
      if (this->Boxes[t].squaredExteriorDistance(p) >= best2)
      {
        continue;
      }
      const Triangle& T = this->Surface.triangles[t];
      const Vec3 q =
        ClosestPointOnTriangle(p, this->Surface.points[T[0]], this->Surface.points[T[1]], this->Surface.points[T[2]]);
      best2 = std::min(best2, (q - p).squaredNorm());
    }
    return std::sqrt(best2);
  }

  const SurfaceMesh& Surface;
  std::vector<Box3> Boxes;
};

/// Signed volume of each component (divergence theorem from one common
/// origin, a surface point, so the terms stay small).
std::vector<double> ComponentVolumes(
  const SurfaceMesh& surface, const std::vector<int>& componentOf, int numberOfComponents)
{
  std::vector<double> volume(numberOfComponents, 0.0);
  const Vec3 origin = surface.points[surface.triangles[0][0]];
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
  {
    const Triangle& T = surface.triangles[t];
    const Vec3 a = surface.points[T[0]] - origin, b = surface.points[T[1]] - origin, c = surface.points[T[2]] - origin;
    volume[componentOf[t]] += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

} // namespace

std::vector<Vec3> SurfaceNesting::HolePoints() const
{
  std::vector<Vec3> holes;
  for (const SurfaceComponent& c : this->components)
  {
    if (c.IsCavity())
    {
      holes.push_back(c.innerPoint);
    }
  }
  return holes;
}

std::vector<int> SurfaceNesting::RegionOfTriangles() const
{
  std::vector<int> region(this->componentOfTriangle.size());
  for (std::size_t t = 0; t < region.size(); ++t)
  {
    region[t] = this->components[this->componentOfTriangle[t]].region;
  }
  return region;
}

std::vector<double> SurfaceNesting::RegionVolumes() const
{
  std::vector<double> volume(this->regions, 0.0);
  for (const SurfaceComponent& c : this->components)
  {
    volume[c.region] += c.IsCavity() ? -c.volume : c.volume;
  }
  return volume;
}

int LabelComponents(const SurfaceMesh& surface, std::vector<int>& componentOfTriangle)
{
  const int numberOfTriangles = static_cast<int>(surface.triangles.size());
  std::vector<std::array<int, 3>> edges; // lo, hi, triangle
  edges.reserve(3 * surface.triangles.size());
  for (int t = 0; t < numberOfTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = surface.triangles[t][k], b = surface.triangles[t][(k + 1) % 3];
      edges.push_back({ std::min(a, b), std::max(a, b), t });
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<int> parent(surface.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t e = 1; e < edges.size(); ++e)
  {
    if (edges[e][0] == edges[e - 1][0] && edges[e][1] == edges[e - 1][1])
    {
      parent[FindRoot(parent, edges[e][2])] = FindRoot(parent, edges[e - 1][2]);
    }
  }
  // Numbered in the order of their first triangle, whatever the union order.
  componentOfTriangle.assign(surface.triangles.size(), -1);
  std::vector<int> numberOfRoot(surface.triangles.size(), -1);
  int count = 0;
  for (int t = 0; t < numberOfTriangles; ++t)
  {
    int& number = numberOfRoot[FindRoot(parent, t)];
    if (number < 0)
    {
      number = count++;
    }
    componentOfTriangle[t] = number;
  }
  return count;
}

void NestComponents(const SurfaceMesh& surface, const std::vector<int>& componentOfTriangle, int numberOfComponents,
  std::vector<int>& depth, std::vector<int>& parent)
{
  const std::vector<Triangle>& triangles = surface.triangles;
  std::vector<Box3> boxes(numberOfComponents);
  std::vector<int> probe(numberOfComponents, -1);
  std::vector<std::vector<int>> members(numberOfComponents);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const int c = componentOfTriangle[t];
    for (const int v : triangles[t])
    {
      boxes[c].extend(surface.points[v]);
    }
    members[c].push_back(static_cast<int>(t));
    if (probe[c] < 0)
    {
      probe[c] = triangles[t][0];
    }
  }
  std::vector<std::vector<int>> enclosing(numberOfComponents);
  for (int c = 0; c < numberOfComponents; ++c)
  {
    const Vec3& p = surface.points[probe[c]];
    for (int other = 0; other < numberOfComponents; ++other)
    {
      if (other == c || !boxes[other].contains(p))
      {
        continue;
      }
      double solidAngle = 0.0;
      for (const int t : members[other])
      {
        const Triangle& T = triangles[t];
        solidAngle += SolidAngle(surface.points[T[0]] - p, surface.points[T[1]] - p, surface.points[T[2]] - p);
      }
      // The winding number solidAngle / 4π is ±1 inside, 0 outside.
      if (std::abs(solidAngle) > 2.0 * Pi)
      {
        enclosing[c].push_back(other);
      }
    }
  }
  depth.assign(numberOfComponents, 1);
  parent.assign(numberOfComponents, -1);
  for (int c = 0; c < numberOfComponents; ++c)
  {
    depth[c] = 1 + static_cast<int>(enclosing[c].size());
  }
  // The components around c form a chain; the deepest of them is its parent.
  for (int c = 0; c < numberOfComponents; ++c)
  {
    for (const int other : enclosing[c])
    {
      if (parent[c] < 0 || depth[other] > depth[parent[c]])
      {
        parent[c] = other;
      }
    }
  }
}

SurfaceNesting AnalyseNesting(const SurfaceMesh& surface)
{
  SurfaceNesting nesting;
  if (surface.triangles.empty())
  {
    nesting.error = "the surface has no triangles";
    return nesting;
  }
  const int count = LabelComponents(surface, nesting.componentOfTriangle);
  std::vector<int> depth, parent;
  NestComponents(surface, nesting.componentOfTriangle, count, depth, parent);
  const std::vector<double> signedVolume = ComponentVolumes(surface, nesting.componentOfTriangle, count);
  nesting.components.resize(count);
  for (int c = 0; c < count; ++c)
  {
    SurfaceComponent& component = nesting.components[c];
    component.depth = depth[c];
    component.parent = parent[c];
    component.volume = std::abs(signedVolume[c]);
    if (!component.IsCavity())
    {
      component.region = nesting.regions++;
    }
  }
  for (SurfaceComponent& component : nesting.components)
  {
    if (component.IsCavity())
    {
      component.region = nesting.components[component.parent].region;
    }
  }

  // Candidate triangles per component: the largest.
  std::vector<std::vector<std::pair<double, int>>> candidates(count);
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
  {
    const Triangle& T = surface.triangles[t];
    const double area = AreaVector(surface.points[T[0]], surface.points[T[1]], surface.points[T[2]]).norm();
    candidates[nesting.componentOfTriangle[t]].emplace_back(area, static_cast<int>(t));
    ++nesting.components[nesting.componentOfTriangle[t]].triangles;
  }
  const TriangleBoxes boxes(surface);
  for (int c = 0; c < count; ++c)
  {
    std::vector<std::pair<double, int>>& list = candidates[c];
    const std::size_t keep = std::min<std::size_t>(kInnerPointCandidates, list.size());
    std::partial_sort(list.begin(), list.begin() + keep, list.end(),
      [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
    SurfaceComponent& component = nesting.components[c];
    // Normals point out of the region the component encloses when its own
    // volume is positive: the ray goes against them, else along them.
    const double inward = signedVolume[c] > 0.0 ? -1.0 : 1.0;
    for (std::size_t k = 0; k < keep; ++k)
    {
      const int t = list[k].second;
      const Triangle& T = surface.triangles[t];
      const Vec3 &a = surface.points[T[0]], &b = surface.points[T[1]], &d = surface.points[T[2]];
      const Vec3 direction = inward * AreaVector(a, b, d).normalized();
      const Vec3 centroid = (a + b + d) / 3.0;
      const double hit = boxes.FirstHit(centroid, direction, t);
      if (!std::isfinite(hit) || !(hit > 0.0))
      {
        continue;
      }
      const Vec3 candidate = centroid + 0.5 * hit * direction;
      const double clearance = boxes.Distance(candidate);
      if (clearance > component.clearance)
      {
        component.clearance = clearance;
        component.innerPoint = candidate;
      }
    }
    if (!(component.clearance > 0.0))
    {
      nesting.error = "no point could be found inside component " + std::to_string(c) + " of the surface";
    }
  }
  return nesting;
}

} // namespace odt
