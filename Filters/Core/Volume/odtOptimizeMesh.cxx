// SPDX-License-Identifier: BSD-3-Clause
#include "odtOptimizeMesh.h"

#include "odtBoundaryGuard.h"
#include "odtGeometry.h"
#include "odtMeshFaces.h"
#include "odtPredicates.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <numeric>
#include <set>

namespace odt
{

const ParameterTable<MeshOptimizerParameters>& MeshOptimizerParameterTable()
{
  using P = MeshOptimizerParameters;
  static const ParameterTable<P> table = [] {
    // The mesher's parameters that mean the same here; the sampling and the
    // boundary (remeshing, sliding, the surface repair) have no part in
    // optimising a given mesh.
    const std::set<std::string> unused = { "NumberOfInteriorPoints", "RemeshBoundary", "NumberOfSurfacePoints",
      "FeatureAngle", "BoundaryVertexSliding", "TargetEdgeLength", "MaximumEdgeLength", "DensityGradation", "SurfaceRepair",
      "SurfaceTolerance" };
    ParameterTable<P> t;
    for (const Parameter<MesherParameters>& p : MesherParameterTable())
    {
      if (!unused.count(p.property))
      {
        t.push_back(MakeNested(&P::stages, p));
      }
    }
    return t;
  }();
  return table;
}

std::string MeshOptimizerParameters::check() const
{
  if (std::string why = CheckRanges(MeshOptimizerParameterTable(), *this); !why.empty())
  {
    return why;
  }
  return this->stages.check();
}

namespace
{

/// The relative difference allowed between the input's volume and the
/// output's: both are sums of the same domain's tetrahedra, so they agree
/// to rounding (measured: ~1e-15); overlapping input tetrahedra count their
/// overlap twice and miss by far more.
constexpr double VolumeTolerance = 1e-9;

std::string Cell(int t)
{
  return "tetrahedron " + std::to_string(t);
}

/// Vertex ids in range and distinct, coordinates finite, every tet
/// positively oriented (exactly).
std::string CheckTets(const MeshOptimizerInput& input)
{
  const int np = static_cast<int>(input.points.size());
  for (int i = 0; i < np; ++i)
  {
    if (!input.points[i].allFinite())
    {
      return "point " + std::to_string(i) + " has a non-finite coordinate";
    }
  }
  if (!input.regions.empty() && input.regions.size() != input.tets.size())
  {
    return "the region array has " + std::to_string(input.regions.size()) + " values for " +
      std::to_string(input.tets.size()) + " tetrahedra";
  }
  int inverted = 0, flat = 0, first = -1;
  for (int t = 0; t < static_cast<int>(input.tets.size()); ++t)
  {
    const Tetrahedron& T = input.tets[t];
    for (int k = 0; k < 4; ++k)
    {
      if (T[k] < 0 || T[k] >= np)
      {
        return Cell(t) + " has a vertex id out of range";
      }
      for (int l = 0; l < k; ++l)
      {
        if (T[k] == T[l])
        {
          return Cell(t) + " repeats a vertex";
        }
      }
    }
    const int sign = TetOrientation(input.points[T[0]], input.points[T[1]], input.points[T[2]], input.points[T[3]]);
    if (sign <= 0)
    {
      (sign < 0 ? inverted : flat) += 1;
      first = first < 0 ? t : first;
    }
  }
  if (inverted + flat > 0)
  {
    const int nt = static_cast<int>(input.tets.size());
    std::string why = std::to_string(inverted) + " inverted and " + std::to_string(flat) +
      " flat tetrahedra on input (first: " + Cell(first) + "); every tetrahedron must have a positive volume";
    if (inverted == nt)
    {
      why += " (all are negatively oriented: the file's vertex order is the mirror of VTK's)";
    }
    return why;
  }
  return {};
}

/// The boundary faces must form a closed 2-manifold: every boundary edge in
/// exactly two boundary faces, and the boundary faces around each vertex one
/// fan (two tets touching at a vertex or an edge only are refused).
std::string CheckBoundaryManifold(const std::vector<Triangle>& boundary)
{
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (int f = 0; f < static_cast<int>(boundary.size()); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = boundary[f][k], b = boundary[f][(k + 1) % 3];
      edges[{ std::min(a, b), std::max(a, b) }].push_back(f);
    }
  }
  for (const auto& [edge, faces] : edges)
  {
    if (faces.size() != 2)
    {
      return "the boundary is not manifold: the edge (" + std::to_string(edge.first) + ", " +
        std::to_string(edge.second) + ") is in " + std::to_string(faces.size()) + " boundary faces (2 expected)";
    }
  }
  // One fan per vertex: union the faces around each vertex across the edges
  // they share at it, then count the classes.
  std::vector<int> parent(boundary.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int f) {
    while (parent[f] != f)
    {
      f = parent[f] = parent[parent[f]];
    }
    return f;
  };
  std::map<int, std::vector<int>> around;
  for (int f = 0; f < static_cast<int>(boundary.size()); ++f)
  {
    for (int v : boundary[f])
    {
      around[v].push_back(f);
    }
  }
  for (const auto& [v, faces] : around)
  {
    for (int f : faces)
    {
      parent[f] = f;
    }
    for (int f : faces)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int a = boundary[f][k], b = boundary[f][(k + 1) % 3];
        if (a != v && b != v)
        {
          continue;
        }
        for (int g : edges.at({ std::min(a, b), std::max(a, b) }))
        {
          parent[find(g)] = find(f);
        }
      }
    }
    int fans = 0;
    for (int f : faces)
    {
      fans += find(f) == f;
    }
    if (fans != 1)
    {
      return "the boundary is not manifold at vertex " + std::to_string(v) + ": " + std::to_string(fans) +
        " separate fans of boundary faces meet there (tetrahedra touching at a vertex only?)";
    }
  }
  return {};
}

/// Two used vertices at the same coordinates: TetGen would merge them.
std::string CheckCoincident(const std::vector<Vec3>& points, const std::vector<char>& used)
{
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
  {
    if (used[i])
    {
      order.push_back(i);
    }
  }
  const auto less = [&](int a, int b) {
    return std::lexicographical_compare(points[a].data(), points[a].data() + 3, points[b].data(), points[b].data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    if (points[order[i]] == points[order[i - 1]])
    {
      return "points " + std::to_string(order[i - 1]) + " and " + std::to_string(order[i]) +
        " coincide (merge them first, e.g. with ParaView's Clean to Grid)";
    }
  }
  return {};
}

/// What the checks and the constraint search give the driver.
struct Prepared
{
  SurfaceMesh constraints;   ///< locked points, constraining triangles
  std::vector<int> locked;   ///< input id of each locked point
  std::vector<int> free;     ///< input id of each free point
  std::vector<Vec3> freePoints;
};

/// The checks, the boundary and interface faces, the locked and free
/// vertices; false with result.error set on bad input.
bool Prepare(const MeshOptimizerInput& input, MeshOptimizerResult& result, Prepared& out)
{
  if (input.tets.empty())
  {
    result.error = "the input mesh has no tetrahedra";
    return false;
  }
  if (std::string why = CheckTets(input); !why.empty())
  {
    result.error = why;
    return false;
  }
  const int np = static_cast<int>(input.points.size());
  std::vector<char> used(np, 0), locked(np, 0);
  for (const Tetrahedron& t : input.tets)
  {
    for (int v : t)
    {
      used[v] = 1;
    }
  }
  // Before the faces: coincident points make the faces look non-manifold.
  if (std::string why = CheckCoincident(input.points, used); !why.empty())
  {
    result.error = why;
    return false;
  }
  std::vector<MeshFace> faces;
  if (std::string why; !CollectFaces(input.tets, faces, why))
  {
    result.error = "the input is not a valid tetrahedral mesh: " + why;
    return false;
  }
  std::vector<Triangle> boundary, interfaces;
  for (const MeshFace& f : faces)
  {
    if (f.other < 0)
    {
      boundary.push_back(f.vertices);
    }
    else if (!input.regions.empty() && input.regions[f.tet] != input.regions[f.other])
    {
      interfaces.push_back(f.vertices);
    }
  }
  if (std::string why = CheckBoundaryManifold(boundary); !why.empty())
  {
    result.error = why;
    return false;
  }
  std::vector<Triangle> all = boundary;
  all.insert(all.end(), interfaces.begin(), interfaces.end());
  for (const Triangle& t : all)
  {
    for (int v : t)
    {
      locked[v] = 1;
    }
  }
  // The guard on the input numbering (every point given; the unused and
  // free ones are in no triangle and do not matter to it).
  const BoundaryGuard guard(SurfaceMesh{ input.points, all });
  for (int i = 0; i < np; ++i)
  {
    if (used[i] && !locked[i] && guard.DistanceToBoundary(input.points[i], guard.GetMargin()) < guard.GetMargin())
    {
      locked[i] = 1;
      ++result.lockedInteriorVertices;
    }
  }
  std::vector<int> index(np, -1);
  for (int i = 0; i < np; ++i)
  {
    if (used[i] && locked[i])
    {
      index[i] = static_cast<int>(out.locked.size());
      out.locked.push_back(i);
      out.constraints.points.push_back(input.points[i]);
    }
    else if (used[i])
    {
      out.free.push_back(i);
      out.freePoints.push_back(input.points[i]);
    }
    else
    {
      ++result.unusedPoints;
    }
  }
  for (const Triangle& t : all)
  {
    out.constraints.triangles.push_back({ index[t[0]], index[t[1]], index[t[2]] });
  }
  result.boundaryFaces = static_cast<int>(boundary.size());
  result.interfaceFaces = static_cast<int>(interfaces.size());
  return true;
}

double Volume(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets)
{
  double v = 0.0;
  for (const Tetrahedron& t : tets)
  {
    v += SignedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
  }
  return v;
}

/// result.source: locked vertices by their index, free ones where they sit
/// exactly on their input position.
void MapSources(const Prepared& prepared, MeshOptimizerResult& result)
{
  const TetMesh& mesh = result.mesher.mesh;
  result.source.assign(mesh.points.size(), -1);
  const int nb = mesh.numberOfBoundaryPoints;
  for (int i = 0; i < nb; ++i)
  {
    result.source[i] = prepared.locked[i];
  }
  const auto less = [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::map<Vec3, int, decltype(less)> where(less);
  for (std::size_t k = 0; k < prepared.free.size(); ++k)
  {
    where.emplace(prepared.freePoints[k], prepared.free[k]);
  }
  for (std::size_t i = nb; i < mesh.points.size(); ++i)
  {
    const auto it = where.find(mesh.points[i]);
    if (it != where.end())
    {
      result.source[i] = it->second;
    }
  }
}

void Run(const MeshOptimizerInput& input, const DensityField& density, const MeshOptimizerParameters& parameters,
  Visitor* visitor, MeshOptimizerResult& result)
{
  if (std::string why = parameters.check(); !why.empty())
  {
    result.error = "Invalid parameters: " + why;
    return;
  }
  Prepared prepared;
  if (!Prepare(input, result, prepared))
  {
    return;
  }
  result.input = SummarizeQuality(TetMesh{ input.points, input.tets, 0 }, parameters.stages.sliverAngleBound);
  result.inputVolume = Volume(input.points, input.tets);
  result.constraints = prepared.constraints;
  MesherParameters stages = parameters.stages;
  stages.improvement.boundaryVertexSliding = false;
  GivenStart start;
  start.freePoints = prepared.freePoints;
  start.volume = result.inputVolume;
  GenerateMeshFrom(prepared.constraints, start, density, stages, result.mesher, visitor);
  if (!result.mesher.error.empty())
  {
    result.error = "Optimisation failed: " + result.mesher.error;
    return;
  }
  const double volume = Volume(result.mesher.mesh.points, result.mesher.mesh.tets);
  if (std::abs(volume - result.inputVolume) > VolumeTolerance * result.inputVolume)
  {
    result.error = "the constrained Delaunay tetrahedralisation of the input's points has volume " +
      std::to_string(volume) + " where the input's tetrahedra add up to " + std::to_string(result.inputVolume) +
      " (normalised units): the input's tetrahedra overlap";
    return;
  }
  MapSources(prepared, result);
}

} // namespace

MeshOptimizerResult OptimizeMesh(const MeshOptimizerInput& input, const DensityField& density,
  const MeshOptimizerParameters& parameters, Visitor* visitor)
{
  MeshOptimizerResult result;
  try
  {
    Run(input, density, parameters, visitor, result);
  }
  catch (const std::bad_alloc&)
  {
    result.error = "out of memory";
  }
  catch (const std::exception& e)
  {
    result.error = std::string("internal error: ") + e.what();
  }
  if (!result.error.empty())
  {
    result.mesher.mesh = TetMesh();
    result.mesher.density.clear();
    result.source.clear();
  }
  return result;
}

} // namespace odt
