// SPDX-License-Identifier: BSD-3-Clause
#include "odtSurfaceCheck.h"

#include "odtSurfaceComponents.h"

#include <Eigen/Geometry>
#include "odtPredicates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

namespace odt
{
namespace
{

using Vec2 = Eigen::Vector2d;
using Box3 = Eigen::AlignedBox3d;

// Shewchuk's static error-bound coefficient of orient2d: a determinant whose
// magnitude is below it times the permanent may have the wrong sign, and is
// reported as 0 (uncertain, treated as touching). 3D signs are exact
// (odtPredicates.h).
constexpr double kOrient2dBound = (3.0 + 16.0 * detail::PredicateEpsilon) * detail::PredicateEpsilon;

constexpr double kDegenerateAreaFactor = 1e-14;

// Orient3d (odtPredicates.h): the sign of det[a - d, b - d, c - d], positive
// when d is below the plane of a, b, c seen counter-clockwise from above;
// exact, so nearly coplanar points (every flat face of a rotated CAD part)
// are decided by the adaptive stage.

/// Sign of det[a - c, b - c]: positive when a, b, c turn counter-clockwise; 0 when not certain.
int Orient2d(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  const double bound = kOrient2dBound * (std::abs(left) + std::abs(right));
  return det > bound ? 1 : (det < -bound ? -1 : 0);
}

/// Drops the coordinate along which a plane's normal is largest, so a
/// non-degenerate triangle in that plane stays non-degenerate in 2D.
struct PlaneProjection
{
  int u = 0;
  int v = 1;

  PlaneProjection(const Vec3& a, const Vec3& b, const Vec3& c)
  {
    int dropped = 0;
    (b - a).cross(c - a).cwiseAbs().maxCoeff(&dropped);
    u = (dropped + 1) % 3;
    v = (dropped + 2) % 3;
  }

  Vec2 operator()(const Vec3& p) const { return { p[u], p[v] }; }
};

/// Whether r, known to be collinear with p and q, lies on the closed segment pq.
bool CollinearPointOnSegment(const Vec2& p, const Vec2& q, const Vec2& r)
{
  return r.x() >= std::min(p.x(), q.x()) && r.x() <= std::max(p.x(), q.x()) &&
    r.y() >= std::min(p.y(), q.y()) && r.y() <= std::max(p.y(), q.y());
}

/// Closed segments pq and rs intersect (touching included).
bool SegmentsIntersect2d(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s)
{
  const int r_pq = Orient2d(p, q, r);
  const int s_pq = Orient2d(p, q, s);
  const int p_rs = Orient2d(r, s, p);
  const int q_rs = Orient2d(r, s, q);
  if (r_pq * s_pq < 0 && p_rs * q_rs < 0)
  {
    return true;
  }
  return (r_pq == 0 && CollinearPointOnSegment(p, q, r)) ||
    (s_pq == 0 && CollinearPointOnSegment(p, q, s)) ||
    (p_rs == 0 && CollinearPointOnSegment(r, s, p)) ||
    (q_rs == 0 && CollinearPointOnSegment(r, s, q));
}

/// Signs that are not a mix of positive and negative: the point lies on the
/// closed side of every edge (or the line passes through every edge's side).
bool NoOppositeSigns(int s0, int s1, int s2)
{
  const bool anyPositive = s0 > 0 || s1 > 0 || s2 > 0;
  const bool anyNegative = s0 < 0 || s1 < 0 || s2 < 0;
  return !(anyPositive && anyNegative);
}

bool PointInTriangle2d(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c)
{
  return NoOppositeSigns(Orient2d(a, b, p), Orient2d(b, c, p), Orient2d(c, a, p));
}

bool SegmentIntersectsTriangle2d(
  const Vec2& s, const Vec2& e, const Vec2& a, const Vec2& b, const Vec2& c)
{
  return PointInTriangle2d(s, a, b, c) || PointInTriangle2d(e, a, b, c) ||
    SegmentsIntersect2d(s, e, a, b) || SegmentsIntersect2d(s, e, b, c) ||
    SegmentsIntersect2d(s, e, c, a);
}

/// Closed segment se intersects closed triangle abc.
bool SegmentIntersectsTriangle(
  const Vec3& s, const Vec3& e, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const int sSide = Orient3d(a, b, c, s);
  const int eSide = Orient3d(a, b, c, e);
  if (sSide * eSide > 0)
  {
    return false;
  }
  if (sSide == 0 && eSide == 0)
  {
    const PlaneProjection project(a, b, c);
    return SegmentIntersectsTriangle2d(project(s), project(e), project(a), project(b), project(c));
  }
  // The segment reaches the plane; its line pierces the triangle iff it
  // passes each edge with the same handedness.
  return NoOppositeSigns(Orient3d(s, e, a, b), Orient3d(s, e, b, c), Orient3d(s, e, c, a));
}

using TriangleCorners = std::array<const Vec3*, 3>;

/// All corners of `triangle` strictly on one side of the plane of `plane`.
bool StrictlyOnOneSide(const TriangleCorners& plane, const TriangleCorners& triangle)
{
  const int s0 = Orient3d(*plane[0], *plane[1], *plane[2], *triangle[0]);
  const int s1 = Orient3d(*plane[0], *plane[1], *plane[2], *triangle[1]);
  const int s2 = Orient3d(*plane[0], *plane[1], *plane[2], *triangle[2]);
  return (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0);
}

/// Closed triangles p and q, with no vertex in common, intersect. Their
/// intersection, when not empty, is convex and its extreme points lie on the
/// boundary of p or q, so some edge of one meets the other.
bool TrianglesIntersect(const TriangleCorners& p, const TriangleCorners& q)
{
  if (StrictlyOnOneSide(q, p) || StrictlyOnOneSide(p, q))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    if (SegmentIntersectsTriangle(*p[k], *p[(k + 1) % 3], *q[0], *q[1], *q[2]) ||
      SegmentIntersectsTriangle(*q[k], *q[(k + 1) % 3], *p[0], *p[1], *p[2]))
    {
      return true;
    }
  }
  return false;
}

/// Triangles (v, a, b) and (v, c, d) sharing only vertex v meet anywhere
/// else iff an edge opposite v meets the other triangle: their common part is
/// convex and contains v, so when it is more than v its far end is where it
/// leaves one of the triangles, which is through the edge opposite v.
bool SharedVertexTrianglesIntersect(
  const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return SegmentIntersectsTriangle(a, b, v, c, d) || SegmentIntersectsTriangle(c, d, v, a, b);
}

/// Triangles (a, b, c) and (a, b, d) sharing edge ab meet only on ab unless
/// they are coplanar with c and d on the same side of ab (a fold).
bool SharedEdgeTrianglesOverlap(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  if (Orient3d(a, b, c, d) != 0)
  {
    return false;
  }
  const PlaneProjection project(a, b, c);
  const Vec2 pa = project(a);
  const Vec2 pb = project(b);
  // c is certainly off ab (the triangle is not degenerate); an uncertain d counts as a fold.
  return Orient2d(pa, pb, project(c)) * Orient2d(pa, pb, project(d)) >= 0;
}

/// Whether two distinct triangles of the surface intersect other than in
/// the vertices or edge they share.
bool TrianglePairIntersects(const std::vector<Vec3>& x, const Triangle& s, const Triangle& t)
{
  int shared = 0;
  int sharedInS = -1;
  int sharedInT = -1;
  int unsharedInS = 0;
  int unsharedInT = 0;
  for (int i = 0; i < 3; ++i)
  {
    bool found = false;
    for (int j = 0; j < 3; ++j)
    {
      if (s[i] == t[j])
      {
        ++shared;
        sharedInS = i;
        sharedInT = j;
        found = true;
      }
    }
    if (!found)
    {
      unsharedInS = i;
    }
  }
  for (int j = 0; j < 3; ++j)
  {
    if (t[j] != s[0] && t[j] != s[1] && t[j] != s[2])
    {
      unsharedInT = j;
    }
  }
  switch (shared)
  {
    case 0:
      // Disjoint bounding boxes cannot meet (compared exactly, so touching
      // boxes go on to the exact test): callers such as the repair's
      // crossing checks test many far-apart pairs, and the exact predicates
      // on nearly degenerate triangles are slow (the femur at 500 points
      // spent 80% of 11 s in them).
      for (int k = 0; k < 3; ++k)
      {
        const double sLo = std::min({ x[s[0]][k], x[s[1]][k], x[s[2]][k] });
        const double sHi = std::max({ x[s[0]][k], x[s[1]][k], x[s[2]][k] });
        const double tLo = std::min({ x[t[0]][k], x[t[1]][k], x[t[2]][k] });
        const double tHi = std::max({ x[t[0]][k], x[t[1]][k], x[t[2]][k] });
        if (sHi < tLo || tHi < sLo)
        {
          return false;
        }
      }
      return TrianglesIntersect(
        { &x[s[0]], &x[s[1]], &x[s[2]] }, { &x[t[0]], &x[t[1]], &x[t[2]] });
    case 1:
      return SharedVertexTrianglesIntersect(x[s[sharedInS]], x[s[(sharedInS + 1) % 3]],
        x[s[(sharedInS + 2) % 3]], x[t[(sharedInT + 1) % 3]], x[t[(sharedInT + 2) % 3]]);
    case 2:
      return SharedEdgeTrianglesOverlap(x[s[(unsharedInS + 1) % 3]], x[s[(unsharedInS + 2) % 3]],
        x[s[unsharedInS]], x[t[unsharedInT]]);
    default: // the same triangle twice
      return true;
  }
}

std::string CountOf(int count, const char* singular, const char* plural)
{
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

bool CheckNotEmpty(const SurfaceMesh& surface, SurfaceReport& report)
{
  if (surface.points.empty())
  {
    report.message = "empty surface: no points";
  }
  else if (surface.triangles.empty())
  {
    report.message = "empty surface: no triangles";
  }
  return report.message.empty();
}

bool CheckFinite(const SurfaceMesh& surface, SurfaceReport& report)
{
  int nonFinite = 0;
  int first = -1;
  for (std::size_t i = 0; i < surface.points.size(); ++i)
  {
    if (!surface.points[i].allFinite())
    {
      first = nonFinite++ == 0 ? static_cast<int>(i) : first;
    }
  }
  if (nonFinite > 0)
  {
    report.message = "non-finite coordinates (NaN or inf): " +
      CountOf(nonFinite, "point", "points") + " (first: point " + std::to_string(first) + ")";
  }
  return nonFinite == 0;
}

bool CheckIndices(const SurfaceMesh& surface, SurfaceReport& report)
{
  const int numberOfPoints = static_cast<int>(surface.points.size());
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
  {
    const Triangle& triangle = surface.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const bool outOfRange = triangle[k] < 0 || triangle[k] >= numberOfPoints;
      if (outOfRange || triangle[k] == triangle[(k + 1) % 3])
      {
        report.message = "invalid triangle " + std::to_string(t) + ": vertex index " +
          std::to_string(triangle[k]) +
          (outOfRange ? " out of range [0, " + std::to_string(numberOfPoints) + ")" : " repeated");
        return false;
      }
    }
  }
  return true;
}

/// Bounding box of the points used by triangles (unused points are ignored everywhere).
Box3 UsedBounds(const SurfaceMesh& surface)
{
  Box3 bounds;
  for (const Triangle& triangle : surface.triangles)
  {
    for (const int vertex : triangle)
    {
      bounds.extend(surface.points[vertex]);
    }
  }
  return bounds;
}

/// The triangles of area at most kDegenerateAreaFactor × the squared diagonal of `bounds`.
std::vector<int> DegenerateTriangles(const SurfaceMesh& surface, const Box3& bounds)
{
  const double minArea = kDegenerateAreaFactor * bounds.sizes().squaredNorm();
  std::vector<int> degenerate;
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
  {
    const Triangle& triangle = surface.triangles[t];
    const Vec3& a = surface.points[triangle[0]];
    const double area =
      0.5 * (surface.points[triangle[1]] - a).cross(surface.points[triangle[2]] - a).norm();
    if (area <= minArea)
    {
      degenerate.push_back(static_cast<int>(t));
    }
  }
  return degenerate;
}

bool CheckNondegenerate(const SurfaceMesh& surface, const Box3& bounds, SurfaceReport& report)
{
  const std::vector<int> degenerate = DegenerateTriangles(surface, bounds);
  report.degenerateTriangles = static_cast<int>(degenerate.size());
  const int first = degenerate.empty() ? -1 : degenerate.front();
  if (report.degenerateTriangles > 0)
  {
    report.message = "degenerate triangles (near-zero area): " +
      CountOf(report.degenerateTriangles, "triangle", "triangles") + " (first: triangle " +
      std::to_string(first) + ")";
  }
  return report.degenerateTriangles == 0;
}

/// Position (0, 1, 2) of `vertex` in `triangle`, which must contain it.
int CornerOf(const Triangle& triangle, int vertex)
{
  return triangle[0] == vertex ? 0 : (triangle[1] == vertex ? 1 : 2);
}

/**
 * Counts boundary and non-manifold edges; when every edge has exactly two
 * triangles, fills `neighbours` (3 * triangle + k: the triangle across the
 * edge from corner k to corner k + 1).
 */
bool CheckEdges(const SurfaceMesh& surface, std::vector<int>& neighbours, SurfaceReport& report)
{
  struct TriangleEdge
  {
    int lo, hi, slot;
  };
  const int numberOfTriangles = static_cast<int>(surface.triangles.size());
  std::vector<TriangleEdge> edges;
  edges.reserve(3 * surface.triangles.size());
  for (int t = 0; t < numberOfTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = surface.triangles[t][k];
      const int b = surface.triangles[t][(k + 1) % 3];
      edges.push_back({ std::min(a, b), std::max(a, b), 3 * t + k });
    }
  }
  std::sort(edges.begin(), edges.end(), [](const TriangleEdge& e, const TriangleEdge& f) {
    return e.lo != f.lo ? e.lo < f.lo : (e.hi != f.hi ? e.hi < f.hi : e.slot < f.slot);
  });
  neighbours.assign(edges.size(), -1);
  for (std::size_t begin = 0; begin < edges.size();)
  {
    std::size_t end = begin + 1;
    while (end < edges.size() && edges[end].lo == edges[begin].lo &&
      edges[end].hi == edges[begin].hi)
    {
      ++end;
    }
    if (end - begin == 1)
    {
      ++report.boundaryEdges;
    }
    else if (end - begin > 2)
    {
      ++report.nonManifoldEdges;
    }
    else
    {
      neighbours[edges[begin].slot] = edges[begin + 1].slot / 3;
      neighbours[edges[begin + 1].slot] = edges[begin].slot / 3;
    }
    begin = end;
  }
  const std::string nonManifold =
    CountOf(report.nonManifoldEdges, "non-manifold edge", "non-manifold edges") +
    " (used by more than two triangles)";
  if (report.boundaryEdges > 0)
  {
    report.message = "open surface: " +
      CountOf(report.boundaryEdges, "boundary edge", "boundary edges") +
      (report.nonManifoldEdges > 0 ? ", " + nonManifold : std::string());
  }
  else if (report.nonManifoldEdges > 0)
  {
    report.message = "non-manifold surface: " + nonManifold;
  }
  return report.message.empty();
}

int FindRoot(std::vector<int>& parent, int x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/**
 * Each vertex of an edge-manifold surface must have a single fan of
 * triangles. Triangle corners at the same vertex are joined through the
 * edges they share; a vertex whose corners end up in several groups is where
 * separate sheets touch.
 */
bool CheckVertexFans(
  const SurfaceMesh& surface, const std::vector<int>& neighbours, SurfaceReport& report)
{
  const std::vector<Triangle>& triangles = surface.triangles;
  std::vector<int> cornerGroup(3 * triangles.size());
  std::iota(cornerGroup.begin(), cornerGroup.end(), 0);
  for (std::size_t slot = 0; slot < neighbours.size(); ++slot)
  {
    const int t = static_cast<int>(slot / 3);
    const int across = neighbours[slot];
    for (const int vertex : { triangles[t][slot % 3], triangles[t][(slot + 1) % 3] })
    {
      const int mine = FindRoot(cornerGroup, 3 * t + CornerOf(triangles[t], vertex));
      const int theirs = FindRoot(cornerGroup, 3 * across + CornerOf(triangles[across], vertex));
      cornerGroup[mine] = theirs;
    }
  }
  std::vector<int> fanOfVertex(surface.points.size(), -1);
  std::vector<char> counted(surface.points.size(), 0);
  int first = -1;
  for (std::size_t corner = 0; corner < cornerGroup.size(); ++corner)
  {
    const int vertex = triangles[corner / 3][corner % 3];
    const int fan = FindRoot(cornerGroup, static_cast<int>(corner));
    if (fanOfVertex[vertex] < 0)
    {
      fanOfVertex[vertex] = fan;
    }
    else if (fanOfVertex[vertex] != fan && !counted[vertex])
    {
      counted[vertex] = 1;
      first = report.nonManifoldVertices++ == 0 ? vertex : first;
    }
  }
  if (report.nonManifoldVertices > 0)
  {
    report.message = "non-manifold vertices: " +
      CountOf(report.nonManifoldVertices, "vertex", "vertices") +
      " where separate sheets of the surface touch (first: point " + std::to_string(first) + ")";
  }
  return report.nonManifoldVertices == 0;
}

/**
 * Splits the surface into edge-connected components and decides, per
 * triangle, whether it must be reversed to agree with its neighbours (two
 * neighbours agree when they use their shared edge in opposite directions).
 * Of the two consistent orientations of a component the one reversing fewer
 * triangles is kept; which way it faces is settled later by volume.
 */
bool OrientConsistently(const SurfaceMesh& surface, const std::vector<int>& neighbours,
  std::vector<int>& componentOf, std::vector<char>& reverse, SurfaceReport& report)
{
  const std::vector<Triangle>& triangles = surface.triangles;
  const int numberOfTriangles = static_cast<int>(triangles.size());
  componentOf.assign(triangles.size(), -1);
  reverse.assign(triangles.size(), 0);
  std::vector<int> members;
  for (int seed = 0; seed < numberOfTriangles; ++seed)
  {
    if (componentOf[seed] >= 0)
    {
      continue;
    }
    const int component = report.components++;
    members.assign(1, seed);
    componentOf[seed] = component;
    int reversedInComponent = 0;
    for (std::size_t next = 0; next < members.size(); ++next)
    {
      const int t = members[next];
      for (int k = 0; k < 3; ++k)
      {
        const int across = neighbours[3 * t + k];
        const int from = triangles[t][k];
        const int to = triangles[t][(k + 1) % 3];
        const Triangle& other = triangles[across];
        const bool sameDirection = other[(CornerOf(other, from) + 1) % 3] == to;
        const char required = static_cast<char>(reverse[t] != sameDirection);
        if (componentOf[across] < 0)
        {
          componentOf[across] = component;
          reverse[across] = required;
          reversedInComponent += required;
          members.push_back(across);
        }
        else if (reverse[across] != required)
        {
          report.message = "non-orientable surface: connected component " +
            std::to_string(component) + " cannot be oriented consistently";
          return false;
        }
      }
    }
    if (2 * reversedInComponent > static_cast<int>(members.size()))
    {
      for (const int t : members)
      {
        reverse[t] = !reverse[t];
      }
      reversedInComponent = static_cast<int>(members.size()) - reversedInComponent;
    }
    report.reorientedTriangles += reversedInComponent;
  }
  return true;
}

/**
 * Counts the pairs of triangles that intersect improperly. Candidate pairs
 * come from a uniform grid of cells about one triangle across: every
 * triangle is listed in the cells its bounding box overlaps, and a pair is
 * tested only in the lowest cell shared by both boxes, so once.
 */
bool CheckSelfIntersections(
  const SurfaceMesh& surface, const std::vector<int>& componentOf, const Box3& bounds, SurfaceReport& report)
{
  const std::vector<Triangle>& triangles = surface.triangles;
  const int numberOfTriangles = static_cast<int>(triangles.size());
  std::vector<Box3> boxes(triangles.size());
  double meanExtent = 0.0;
  for (int t = 0; t < numberOfTriangles; ++t)
  {
    for (const int vertex : triangles[t])
    {
      boxes[t].extend(surface.points[vertex]);
    }
    meanExtent += boxes[t].sizes().maxCoeff() / numberOfTriangles;
  }

  // Large triangles overlap many cells; coarsen the grid until the cell
  // lists stay within a small multiple of the triangle count.
  constexpr std::int64_t kMaxCellsPerAxis = 1024;
  const std::int64_t entryBudget = 16 * static_cast<std::int64_t>(numberOfTriangles);
  const Vec3 extent = bounds.sizes();
  std::array<std::int64_t, 3> dims{};
  Vec3 cellsPerUnit;
  std::vector<std::array<std::int64_t, 6>> cellRanges(triangles.size()); // lo xyz, hi xyz
  std::int64_t entries = 0;
  // Terminates: a single cell gives exactly one entry per triangle.
  for (double cellSize = meanExtent;; cellSize *= 2.0)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const double cells = std::ceil(extent[axis] / cellSize);
      dims[axis] = std::max<std::int64_t>(1,
        static_cast<std::int64_t>(std::min(cells, static_cast<double>(kMaxCellsPerAxis))));
      cellsPerUnit[axis] = extent[axis] > 0.0 ? dims[axis] / extent[axis] : 0.0;
    }
    entries = 0;
    for (int t = 0; t < numberOfTriangles; ++t)
    {
      std::int64_t covered = 1;
      for (int axis = 0; axis < 3; ++axis)
      {
        const auto cellOf = [&](double coordinate) {
          return std::clamp<std::int64_t>(
            static_cast<std::int64_t>((coordinate - bounds.min()[axis]) * cellsPerUnit[axis]), 0,
            dims[axis] - 1);
        };
        cellRanges[t][axis] = cellOf(boxes[t].min()[axis]);
        cellRanges[t][axis + 3] = cellOf(boxes[t].max()[axis]);
        covered *= cellRanges[t][axis + 3] - cellRanges[t][axis] + 1;
      }
      entries += covered;
    }
    if (entries <= entryBudget)
    {
      break;
    }
  }
  const auto cellId = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * dims[1] + j) * dims[2] + k;
  };

  std::vector<std::pair<std::int64_t, int>> cellEntries; // (cell, triangle)
  cellEntries.reserve(entries);
  for (int t = 0; t < numberOfTriangles; ++t)
  {
    const std::array<std::int64_t, 6>& r = cellRanges[t];
    for (std::int64_t i = r[0]; i <= r[3]; ++i)
    {
      for (std::int64_t j = r[1]; j <= r[4]; ++j)
      {
        for (std::int64_t k = r[2]; k <= r[5]; ++k)
        {
          cellEntries.emplace_back(cellId(i, j, k), t);
        }
      }
    }
  }
  std::sort(cellEntries.begin(), cellEntries.end());

  for (std::size_t begin = 0; begin < cellEntries.size();)
  {
    const std::int64_t cell = cellEntries[begin].first;
    std::size_t end = begin + 1;
    while (end < cellEntries.size() && cellEntries[end].first == cell)
    {
      ++end;
    }
    for (std::size_t a = begin; a < end; ++a)
    {
      const int s = cellEntries[a].second;
      for (std::size_t b = a + 1; b < end; ++b)
      {
        const int t = cellEntries[b].second;
        if (!boxes[s].intersects(boxes[t]))
        {
          continue;
        }
        const std::int64_t lowestShared = cellId(std::max(cellRanges[s][0], cellRanges[t][0]),
          std::max(cellRanges[s][1], cellRanges[t][1]),
          std::max(cellRanges[s][2], cellRanges[t][2]));
        if (lowestShared != cell || !TrianglePairIntersects(surface.points, triangles[s], triangles[t]))
        {
          continue;
        }
        ++report.selfIntersections;
        if (report.intersectingPairs.size() < 1000)
        {
          report.intersectingPairs.push_back({ static_cast<int>(s), static_cast<int>(t) });
        }
      }
    }
    begin = end;
  }
  // Two closed components that cross each other (overlapping bodies) are
  // not a domain with cavities: say so rather than just "self-intersecting".
  const auto across = std::find_if(report.intersectingPairs.begin(), report.intersectingPairs.end(),
    [&](const std::array<int, 2>& pair) { return componentOf[pair[0]] != componentOf[pair[1]]; });
  if (across != report.intersectingPairs.end())
  {
    const int a = componentOf[(*across)[0]], b = componentOf[(*across)[1]];
    report.message = "self-intersecting surface: components " + std::to_string(std::min(a, b)) + " and " +
      std::to_string(std::max(a, b)) + " of the surface intersect each other (closed parts may nest but not cross): " +
      CountOf(report.selfIntersections, "pair", "pairs") + " of triangles intersect (first across them: triangles " +
      std::to_string((*across)[0]) + " and " + std::to_string((*across)[1]) + ")";
  }
  else if (report.selfIntersections > 0)
  {
    report.message = "self-intersecting surface: " +
      CountOf(report.selfIntersections, "pair", "pairs") +
      " of triangles intersect (first: triangles " +
      std::to_string(report.intersectingPairs.front()[0]) + " and " +
      std::to_string(report.intersectingPairs.front()[1]) + ")";
  }
  return report.selfIntersections == 0;
}

/**
 * Flips whole (consistently oriented) components so that normals face out
 * of the domain: a component at odd depth (odtSurfaceComponents.h) bounds
 * material on its inside (positive volume), one at even depth bounds a
 * cavity (negative volume).
 */
void OrientOutward(SurfaceMesh& surface, const std::vector<int>& componentOf, SurfaceReport& report)
{
  const int numberOfComponents = report.components;
  std::vector<Triangle>& triangles = surface.triangles;
  std::vector<int> depth, parent;
  NestComponents(surface, componentOf, numberOfComponents, depth, parent);
  const Vec3 origin = surface.points[triangles[0][0]];
  std::vector<double> volume(numberOfComponents, 0.0);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Vec3 a = surface.points[triangles[t][0]] - origin;
    const Vec3 b = surface.points[triangles[t][1]] - origin;
    const Vec3 d = surface.points[triangles[t][2]] - origin;
    volume[componentOf[t]] += a.dot(b.cross(d)) / 6.0;
  }
  std::vector<char> flip(numberOfComponents, 0);
  int flippedComponents = 0;
  for (int c = 0; c < numberOfComponents; ++c)
  {
    const bool shouldBePositive = depth[c] % 2 == 1;
    if ((volume[c] > 0.0) != shouldBePositive)
    {
      flip[c] = 1;
      volume[c] = -volume[c];
      ++flippedComponents;
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    if (flip[componentOf[t]])
    {
      std::swap(triangles[t][1], triangles[t][2]);
    }
  }

  report.flipped = flippedComponents > 0;
  if (flippedComponents == numberOfComponents)
  {
    report.warnings.push_back("flipped all triangles to face outward");
  }
  else if (flippedComponents > 0)
  {
    report.warnings.push_back("flipped " + std::to_string(flippedComponents) + " of " +
      std::to_string(numberOfComponents) +
      " components so that normals face out of the domain (cavities face inward)");
  }
  report.enclosedVolume = std::accumulate(volume.begin(), volume.end(), 0.0);
}

} // namespace

SurfaceReport CheckAndRepairSurface(SurfaceMesh& surface)
{
  SurfaceReport report;
  if (!CheckNotEmpty(surface, report) || !CheckFinite(surface, report) ||
    !CheckIndices(surface, report))
  {
    return report;
  }
  const Box3 bounds = UsedBounds(surface);
  std::vector<int> neighbours;
  if (!CheckNondegenerate(surface, bounds, report) || !CheckEdges(surface, neighbours, report) ||
    !CheckVertexFans(surface, neighbours, report))
  {
    return report;
  }
  std::vector<int> componentOf;
  std::vector<char> reverse;
  // Intersections do not depend on orientation, so they are checked before
  // any repair: the surface is only modified when it is usable.
  if (!OrientConsistently(surface, neighbours, componentOf, reverse, report) ||
    !CheckSelfIntersections(surface, componentOf, bounds, report))
  {
    return report;
  }
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
  {
    if (reverse[t])
    {
      std::swap(surface.triangles[t][1], surface.triangles[t][2]);
    }
  }
  if (report.reorientedTriangles > 0)
  {
    report.warnings.push_back("re-oriented " +
      CountOf(report.reorientedTriangles, "triangle", "triangles") +
      " to make the orientation consistent");
  }
  OrientOutward(surface, componentOf, report);
  report.ok = true;
  return report;
}

SurfaceDefects FindSurfaceDefects(const SurfaceMesh& surface)
{
  SurfaceDefects defects;
  SurfaceReport report;
  if (!CheckNotEmpty(surface, report) || !CheckFinite(surface, report) || !CheckIndices(surface, report))
  {
    return defects;
  }
  const Box3 bounds = UsedBounds(surface);
  defects.degenerateTriangles = DegenerateTriangles(surface, bounds);
  // One component: only the message would differ.
  const std::vector<int> componentOf(surface.triangles.size(), 0);
  CheckSelfIntersections(surface, componentOf, bounds, report);
  defects.intersectingPairs = std::move(report.intersectingPairs);
  defects.selfIntersections = report.selfIntersections;
  return defects;
}

bool TrianglesIntersectImproperly(const std::vector<Vec3>& points, const Triangle& s, const Triangle& t)
{
  return TrianglePairIntersects(points, s, t);
}

double SignedVolume(const SurfaceMesh& surface)
{
  if (surface.triangles.empty())
  {
    return 0.0;
  }
  // Measuring from a point of the surface keeps the terms small, so the sum
  // does not cancel badly for surfaces far from the coordinate origin.
  const Vec3 origin = surface.points[surface.triangles[0][0]];
  double sixTimesVolume = 0.0;
  for (const Triangle& triangle : surface.triangles)
  {
    const Vec3 a = surface.points[triangle[0]] - origin;
    const Vec3 b = surface.points[triangle[1]] - origin;
    const Vec3 c = surface.points[triangle[2]] - origin;
    sixTimesVolume += a.dot(b.cross(c));
  }
  return sixTimesVolume / 6.0;
}

} // namespace odt
