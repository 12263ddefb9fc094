// SPDX-License-Identifier: BSD-3-Clause
#include "odtTriangulator.h"
#include "odtTetGenCall.h"
#include "odtBoundaryFaces.h"

#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <chrono>

namespace odt
{
namespace detail
{
void SetTetGenFacets(tetgenio& in, const std::vector<Triangle>& triangles, const std::vector<Vec3>& holes)
{
  in.numberoffacets = static_cast<int>(triangles.size());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    facet.numberofholes = 0;
    facet.holelist = nullptr;
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      facet.polygonlist[0].vertexlist[k] = triangles[f][k];
    }
  }
  in.numberofholes = static_cast<int>(holes.size());
  in.holelist = holes.empty() ? nullptr : new REAL[3 * holes.size()];
  for (std::size_t h = 0; h < holes.size(); ++h)
  {
    for (int k = 0; k < 3; ++k)
    {
      in.holelist[3 * h + k] = holes[h][k];
    }
  }
}
} // namespace detail

TetGenTriangulator::TetGenTriangulator(
  const std::vector<Triangle>& boundaryTriangles, int numberOfBoundaryPoints, const std::vector<Vec3>& holes)
  : Triangles(boundaryTriangles)
  , Holes(holes)
  , NumberOfBoundaryPoints(numberOfBoundaryPoints)
{
}

TriangulationResult TetGenTriangulator::Triangulate(const std::vector<Vec3>& points)
{
  TriangulationResult result;
  const int n = static_cast<int>(points.size());
  if (n < this->NumberOfBoundaryPoints)
  {
    result.message = "fewer points than boundary points";
    return result;
  }
  if (!this->Safety && n > this->NumberOfBoundaryPoints)
  {
    SurfaceMesh boundary;
    boundary.points.assign(points.begin(), points.begin() + this->NumberOfBoundaryPoints);
    boundary.triangles = this->Triangles;
    this->Safety = std::make_unique<BoundaryGuard>(boundary);
  }
  if (n > this->NumberOfBoundaryPoints &&
    !this->Safety->AllClear(points, this->NumberOfBoundaryPoints, MinimumClearance))
  {
    result.status = TriangulationStatus::PointRejected;
    result.message = "a free point is on or too close to the boundary";
    return result;
  }
  TetGenCallLimits limits;
  if (this->SecondsPerPoint > 0.0)
  {
    limits.seconds = std::max(MinimumTimeLimit, TimeLimitFactor * this->SecondsPerPoint * n);
  }
  if (n == this->NumberOfBoundaryPoints)
  {
    limits.keepGoing = this->KeepGoing;
  }
  const auto start = std::chrono::steady_clock::now();
  result = detail::TetGenConstrainedDelaunay(
    points, this->Triangles, this->NumberOfBoundaryPoints, nullptr, this->Holes, limits);
  if (result.status == TriangulationStatus::Ok)
  {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    this->SecondsPerPoint = std::max(this->SecondsPerPoint, seconds / std::max(1, n));
  }
  return result;
}

namespace detail
{
std::string TetGenMesh(const char* switches, const SurfaceMesh& plc, TetMesh& mesh)
{
  tetgenio in, out;
  SetTetGenPoints(in, plc.points);
  SetTetGenFacets(in, plc.triangles, {});
  mesh = TetMesh();
  if (std::string failure = CallTetGen(switches, in, out); !failure.empty())
  {
    return failure;
  }
  for (int i = 0; i < out.numberofpoints; ++i)
  {
    mesh.points.emplace_back(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  }
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    Tetrahedron tet;
    for (int k = 0; k < 4; ++k)
    {
      tet[k] = out.tetrahedronlist[out.numberofcorners * t + k];
    }
    const Vec3& p0 = mesh.points[tet[0]];
    if ((mesh.points[tet[1]] - p0).dot((mesh.points[tet[2]] - p0).cross(mesh.points[tet[3]] - p0)) < 0.0)
    {
      std::swap(tet[2], tet[3]);
    }
    mesh.tets.push_back(tet);
  }
  return {};
}

TriangulationResult TetGenConstrainedDelaunay(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
  int numberOfBoundaryPoints, std::vector<int>* neighbours, const std::vector<Vec3>& holes,
  const TetGenCallLimits& limits)
{
  TriangulationResult result;
  const int n = static_cast<int>(points.size());
  tetgenio in, out;
  detail::SetTetGenPoints(in, points);
  detail::SetTetGenFacets(in, triangles, holes);

  // Q: quiet; p: the input is a PLC; Y: do not split boundary triangles;
  // n: also the neighbour list.
  TetGenOutcome outcome = TetGenOutcome::Failed;
  const std::string failure = detail::CallTetGen(neighbours ? "pYQn" : "pYQ", in, out, limits, &outcome);
  if (!failure.empty())
  {
    result.status = outcome == TetGenOutcome::Stopped ? TriangulationStatus::Stopped : TriangulationStatus::Failed;
    result.message = failure;
    return result;
  }

  // TetGen drops points outside the domain and duplicates, renumbering the
  // rest. Our variables map to input indices, so a dropped point (fewer
  // output points, or the first n not being ours) makes this configuration
  // unusable: report it instead of silently shifting indices.
  if (out.numberofpoints < n)
  {
    result.status = TriangulationStatus::PointRejected;
    result.message = std::to_string(n - out.numberofpoints) + " point(s) outside the domain or coincident";
    return result;
  }
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (out.pointlist[3 * i + k] != points[i][k])
      {
        result.status = TriangulationStatus::PointRejected;
        result.message = "TetGen renumbered the points";
        return result;
      }
    }
  }
  for (int i = n; i < out.numberofpoints; ++i)
  {
    result.steinerPoints.emplace_back(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  }

  result.tets.resize(out.numberoftetrahedra);
  if (neighbours)
  {
    neighbours->assign(out.neighborlist, out.neighborlist + 4 * out.numberoftetrahedra);
  }
  std::vector<char> used(out.numberofpoints, 0);
  const auto point = [&](int i) {
    return Vec3(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  };
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    Tetrahedron tet;
    for (int k = 0; k < 4; ++k)
    {
      tet[k] = out.tetrahedronlist[out.numberofcorners * t + k];
      used[tet[k]] = 1;
    }
    const Vec3 p0 = point(tet[0]);
    const double det = (point(tet[1]) - p0).dot((point(tet[2]) - p0).cross(point(tet[3]) - p0));
    if (det < 0.0)
    {
      std::swap(tet[2], tet[3]);
      if (neighbours)
      {
        std::swap((*neighbours)[4 * t + 2], (*neighbours)[4 * t + 3]);
      }
    }
    result.tets[t] = tet;
  }
  // A free point inside a hole of the PLC is kept in the point list but not
  // used by any tetrahedron: also a rejected configuration.
  for (int i = numberOfBoundaryPoints; i < out.numberofpoints; ++i)
  {
    if (!used[i])
    {
      result.status = TriangulationStatus::PointRejected;
      result.message = "a point is not used by any tetrahedron";
      result.tets.clear();
      return result;
    }
  }
  // With Steiner points, TetGen (even with Y) may have put some on the
  // boundary, splitting input triangles: the output's boundary would no
  // longer be the input's. Such a configuration is rejected too.
  if (!result.steinerPoints.empty())
  {
    const std::vector<BoundaryFace> hull = ExtractBoundaryFaces(result.tets);
    const std::vector<int> input = MatchTriangles(hull, triangles);
    if (std::find(input.begin(), input.end(), -1) != input.end())
    {
      result.status = TriangulationStatus::PointRejected;
      result.message = "TetGen split boundary triangles with Steiner points (" + std::to_string(hull.size()) +
        " boundary faces for " + std::to_string(triangles.size()) + " input triangles)";
      result.tets.clear();
      result.steinerPoints.clear();
      return result;
    }
  }
  result.status = TriangulationStatus::Ok;
  return result;
}
} // namespace detail

} // namespace odt
