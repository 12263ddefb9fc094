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
#include <unordered_map>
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

DistanceOutcome MeasureDistance(const SurfaceMesh& input, const SurfaceMesh& output, double tolerance, double probe)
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
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    Tree tree(mesh.faces().begin(), mesh.faces().end(), mesh);
    tree.accelerate_distance_queries();
    CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(tree);
    const int n = static_cast<int>(input.points.size());
    for (const Triangle& t : input.triangles)
    {
      if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n)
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
      const Vec3 centroid = (a + b + c) / 3.0;
      double d = 0.0;
      for (const Vec3* p : { &a, &b, &c, &centroid })
      {
        d = std::max(d, std::sqrt(CGAL::to_double(tree.squared_distance(ToPoint(*p)))));
      }
      if (d > tolerance)
      {
        const Vec3 normal = (b - a).cross(c - a);
        if (normal.norm() > 0.0)
        {
          const Vec3 step = probe * normal.normalized();
          if (side(ToPoint(centroid + step)) == CGAL::ON_BOUNDED_SIDE &&
            side(ToPoint(centroid - step)) == CGAL::ON_BOUNDED_SIDE)
          {
            ++out.insideTriangles;
            continue;
          }
        }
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
