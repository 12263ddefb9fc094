// SPDX-License-Identifier: BSD-3-Clause
// CGAL's 3D Alpha Wrapping behind odtCGALSurface.h; alone in its
// translation unit because its headers are the heaviest of all.
#include "odtCGALSurface.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <array>
#include <exception>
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

/// Thrown from inside the flood fill to stop it; the wrapper's objects are
/// unwound normally.
struct WrapAborted
{
};

/// Facets treated between two polls of keepGoing (a poll per about a
/// millisecond of flood fill).
constexpr std::size_t FacetsPerPoll = 1024;

/// Alpha_wrap_3's visitor: the defaults, with an abort poll in the loop.
struct AbortingVisitor : CGAL::Alpha_wraps_3::internal::Wrapping_default_visitor
{
  const KeepGoing* keepGoing = nullptr;
  std::size_t facets = 0;

  template <typename Wrapper, typename Gate>
  void before_facet_treatment(const Wrapper&, const Gate&)
  {
    if (++this->facets % FacetsPerPoll == 0 && this->keepGoing && *this->keepGoing && !(*this->keepGoing)())
    {
      throw WrapAborted();
    }
  }
};
} // namespace

WrapOutcome Wrap(const SurfaceMesh& soup, double alpha, double offset, const KeepGoing& keepGoing)
{
  WrapOutcome out;
  try
  {
    std::vector<Point> points;
    points.reserve(soup.points.size());
    for (const Vec3& p : soup.points)
    {
      points.emplace_back(p.x(), p.y(), p.z());
    }
    std::vector<std::array<std::size_t, 3>> faces;
    faces.reserve(soup.triangles.size());
    for (const Triangle& t : soup.triangles)
    {
      faces.push_back({ static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
        static_cast<std::size_t>(t[2]) });
    }
    AbortingVisitor visitor;
    visitor.keepGoing = &keepGoing;
    Mesh wrap;
    CGAL::alpha_wrap_3(
      points, faces, alpha, offset, wrap, CGAL::parameters::default_values(), CGAL::parameters::visitor(visitor));
    std::unordered_map<std::size_t, int> index;
    for (Mesh::Vertex_index v : wrap.vertices())
    {
      index[static_cast<std::size_t>(v)] = static_cast<int>(out.surface.points.size());
      const Point& p = wrap.point(v);
      out.surface.points.emplace_back(p.x(), p.y(), p.z());
    }
    for (Mesh::Face_index f : wrap.faces())
    {
      Triangle t{};
      int k = 0;
      for (Mesh::Vertex_index v : CGAL::vertices_around_face(wrap.halfedge(f), wrap))
      {
        if (k < 3)
        {
          t[k] = index[static_cast<std::size_t>(v)];
        }
        ++k;
      }
      if (k == 3)
      {
        out.surface.triangles.push_back(t);
      }
    }
  }
  catch (const WrapAborted&)
  {
    out.aborted = true;
    out.surface = SurfaceMesh();
  }
  catch (const std::exception& e)
  {
    out.error = std::string("CGAL alpha wrap failed: ") + e.what();
  }
  return out;
}

} // namespace cgal
} // namespace odt
