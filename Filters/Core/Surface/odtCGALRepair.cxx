// SPDX-License-Identifier: BSD-3-Clause
// CGAL Polygon Mesh Processing behind odtCGALSurface.h: soup orientation,
// stitching, hole filling, and the distance/side queries of the report.
#include "odtCGALSurface.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <exception>
#include <iterator>
#include <algorithm>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace odt
{
namespace cgal
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Face = Mesh::Face_index;
using Halfedge = Mesh::Halfedge_index;
using Vertex = Mesh::Vertex_index;
namespace PMP = CGAL::Polygon_mesh_processing;

/// A hole whose cap (the vector area of its border loop, a lower bound of
/// any surface spanning it) is at least this fraction of the area of the
/// connected component it borders is the open side of a sheet, not a hole
/// in a solid: a spherical cap of half-angle θ has the ratio (1 + cos θ)/2,
/// so caps flatter than 60° (ratio above 0.75) are sheets; a hemisphere
/// (0.5) and a box missing a face (0.2) are solids with a hole.
constexpr double SheetCapFraction = 0.75;

Point ToPoint(const Vec3& p)
{
  return Point(p.x(), p.y(), p.z());
}

Vec3 ToVec(const Point& p)
{
  return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

/// The mesh's live vertices and triangular faces as a SurfaceMesh.
SurfaceMesh ToSurface(const Mesh& mesh)
{
  SurfaceMesh s;
  std::unordered_map<std::size_t, int> index;
  s.points.reserve(mesh.number_of_vertices());
  for (Vertex v : mesh.vertices())
  {
    index[static_cast<std::size_t>(v)] = static_cast<int>(s.points.size());
    s.points.push_back(ToVec(mesh.point(v)));
  }
  s.triangles.reserve(mesh.number_of_faces());
  for (Face f : mesh.faces())
  {
    Triangle t{};
    int k = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      if (k < 3)
      {
        t[k] = index[static_cast<std::size_t>(v)];
      }
      ++k;
    }
    if (k == 3)
    {
      s.triangles.push_back(t);
    }
  }
  return s;
}

/// Area vector of the closed loop of border halfedges from h: ½ Σ p_i × p_{i+1}.
double LoopVectorArea(const Mesh& mesh, Halfedge h)
{
  Vec3 sum = Vec3::Zero();
  for (Halfedge e : CGAL::halfedges_around_face(h, mesh))
  {
    sum += ToVec(mesh.point(mesh.source(e))).cross(ToVec(mesh.point(mesh.target(e))));
  }
  return 0.5 * sum.norm();
}
} // namespace

LocalRepairOutcome RepairLocally(const SurfaceMesh& soup, const KeepGoing& keepGoing)
{
  LocalRepairOutcome out;
  try
  {
    std::vector<Point> points;
    points.reserve(soup.points.size());
    for (const Vec3& p : soup.points)
    {
      points.push_back(ToPoint(p));
    }
    std::vector<std::array<std::size_t, 3>> polygons;
    polygons.reserve(soup.triangles.size());
    for (const Triangle& t : soup.triangles)
    {
      polygons.push_back({ static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
        static_cast<std::size_t>(t[2]) });
    }
    const std::size_t before = points.size();
    // Returns false when vertices had to be duplicated (non-manifold or
    // orientation conflicts): counted below from the point count.
    PMP::orient_polygon_soup(points, polygons);
    out.verticesSplit = static_cast<int>(points.size() - before);
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    if (keepGoing && !keepGoing())
    {
      out.aborted = true;
      return out;
    }
    out.bordersStitched = static_cast<int>(PMP::stitch_borders(mesh));
    out.verticesSplit += static_cast<int>(PMP::duplicate_non_manifold_vertices(mesh));

    // Areas of the connected components, for the sheet test of each hole.
    auto component = mesh.add_property_map<Face, std::size_t>("f:odt_component", 0).first;
    const std::size_t components = PMP::connected_components(mesh, component);
    std::vector<double> componentArea(components, 0.0);
    for (Face f : mesh.faces())
    {
      componentArea[component[f]] += CGAL::to_double(PMP::face_area(f, mesh));
    }
    std::vector<Halfedge> holes;
    PMP::extract_boundary_cycles(mesh, std::back_inserter(holes));
    for (Halfedge h : holes)
    {
      if (keepGoing && !keepGoing())
      {
        out.aborted = true;
        return out;
      }
      if (!mesh.is_border(h))
      {
        continue;
      }
      const Face inside = mesh.face(mesh.opposite(h));
      const double area = inside == Mesh::null_face() ? 0.0 : componentArea[component[inside]];
      if (LoopVectorArea(mesh, h) >= SheetCapFraction * area)
      {
        ++out.holesRefused;
        continue;
      }
      std::vector<Face> capFaces;
      std::vector<Vertex> capVertices;
      PMP::triangulate_refine_and_fair_hole(
        mesh, h, std::back_inserter(capFaces), std::back_inserter(capVertices));
      if (!capFaces.empty())
      {
        ++out.holesFilled;
      }
    }
    mesh.remove_property_map(component);
    out.surface = ToSurface(mesh);
  }
  catch (const std::exception& e)
  {
    out.error = std::string("CGAL local repair failed: ") + e.what();
  }
  return out;
}

DistanceOutcome MeasureDistance(
  const SurfaceMesh& input, const SurfaceMesh& output, double tolerance, double minimumArea)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  DistanceOutcome out;
  try
  {
    std::vector<Point> points;
    for (const Vec3& p : output.points)
    {
      points.push_back(ToPoint(p));
    }
    std::vector<std::array<std::size_t, 3>> polygons;
    for (const Triangle& t : output.triangles)
    {
      polygons.push_back({ static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
        static_cast<std::size_t>(t[2]) });
    }
    // An input triangle that is an output triangle (the same three points,
    // either orientation) is at distance 0 exactly; no query for it (the
    // centroid's rounding would give 1e-16 instead).
    const auto keyOf = [](const Vec3& a, const Vec3& b, const Vec3& c) {
      std::array<std::array<double, 3>, 3> k = { { { a.x(), a.y(), a.z() }, { b.x(), b.y(), b.z() },
        { c.x(), c.y(), c.z() } } };
      std::sort(k.begin(), k.end());
      return k;
    };
    struct KeyHash
    {
      std::size_t operator()(const std::array<std::array<double, 3>, 3>& k) const
      {
        std::size_t h = 0;
        for (const auto& p : k)
          for (double d : p)
            h = h * 1000003u ^ std::hash<double>()(d);
        return h;
      }
    };
    std::unordered_set<std::array<std::array<double, 3>, 3>, KeyHash> outputTriangles;
    for (const Triangle& t : output.triangles)
    {
      outputTriangles.insert(keyOf(output.points[t[0]], output.points[t[1]], output.points[t[2]]));
    }
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    Tree tree(mesh.faces().begin(), mesh.faces().end(), mesh);
    tree.accelerate_distance_queries();
    CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(tree);
    const int n = static_cast<int>(input.points.size());
    for (const Triangle& t : input.triangles)
    {
      if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n || t[0] == t[1] ||
        t[1] == t[2] || t[0] == t[2])
      {
        continue;
      }
      const Vec3& a = input.points[t[0]];
      const Vec3& b = input.points[t[1]];
      const Vec3& c = input.points[t[2]];
      if (!a.allFinite() || !b.allFinite() || !c.allFinite())
      {
        continue;
      }
      // A zero-area triangle bounds nothing (its "centroid" may lie on a
      // chord through the solid); it is discarded, not measured.
      if (0.5 * (b - a).cross(c - a).norm() <= minimumArea)
      {
        continue;
      }
      if (outputTriangles.count(keyOf(a, b, c)))
      {
        continue;
      }
      // A point farther than the tolerance from the output and inside the
      // output solid does not bound the solid (a vertex of a triangle that
      // crosses into another shell, an inner shell, a fin): not counted. A
      // triangle all of whose points are so is inside the solid.
      const Vec3 centroid = (a + b + c) / 3.0;
      double d = 0.0;
      int inside = 0;
      for (const Vec3* p : { &a, &b, &c, &centroid })
      {
        const Point q = ToPoint(*p);
        const double e = std::sqrt(CGAL::to_double(tree.squared_distance(q)));
        if (e > tolerance && side(q) == CGAL::ON_BOUNDED_SIDE)
        {
          ++inside;
          continue;
        }
        d = std::max(d, e);
      }
      if (inside == 4)
      {
        ++out.insideTriangles;
        continue;
      }
      out.maximum = std::max(out.maximum, d);
    }
  }
  catch (const std::exception& e)
  {
    out.error = std::string("CGAL distance query failed: ") + e.what();
  }
  return out;
}

} // namespace cgal
} // namespace odt
