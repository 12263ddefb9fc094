// SPDX-License-Identifier: BSD-3-Clause
#include "odtPipeline.h"

#include "odtConstants.h"
#include "odtSurfaceCheck.h"

#include <algorithm>
#include <numeric>

namespace odt
{

namespace
{
/// The boundary remeshing's share of the progress bar.
constexpr double RemeshShare = 0.1;
/// The fewest vertices a closed triangle surface has (a tetrahedron).
constexpr int MinimumSurfacePoints = 4;

/// Replaces result.boundary by its remeshing; false when there is no mesh
/// to make (error, or aborted).
bool RemeshBoundary(PipelineResult& result, const DensityField& density, const DensityField* surfaceDensity,
  const MesherParameters& parameters, Visitor* visitor)
{
  const PowerDensity fromVolume(density, SurfaceDensityExponent);
  const DensityField& rhoS = surfaceDensity ? *surfaceDensity : fromVolume;
  SurfaceRemeshParameters remesh;
  remesh.featureAngle = parameters.featureAngle;
  remesh.maximumMemory = parameters.maximumMemory;
  remesh.numberOfPoints = parameters.numberOfSurfacePoints > 0
    ? parameters.numberOfSurfacePoints
    : MatchingSurfacePoints(result.boundary, density, std::max(1, parameters.numberOfInteriorPoints));
  if (remesh.numberOfPoints <= 0)
  {
    result.error = "Boundary remeshing failed: the input surface could not be tetrahedralised to measure its "
                   "volume; set NumberOfSurfacePoints explicitly.";
    return false;
  }
  remesh.numberOfPoints = std::max(MinimumSurfacePoints, remesh.numberOfPoints);
  PartVisitor progress(visitor, 0.0, RemeshShare);
  result.remeshing = RemeshSurface(result.boundary, rhoS, remesh, &progress);
  if (result.remeshing.aborted)
  {
    result.abortedWhileRemeshing = true;
    return false;
  }
  if (!result.remeshing.error.empty())
  {
    result.error = "Boundary remeshing failed: " + result.remeshing.error;
    return false;
  }
  result.boundary = result.remeshing.surface;
  result.boundarySource = result.remeshing.sourceVertex;
  result.boundaryRemeshed = true;
  return true;
}
} // namespace

PipelineResult MeshSurface(const SurfaceMesh& surface, const DensityField& density,
  const DensityField* surfaceDensity, const MesherParameters& parameters, Visitor* visitor)
{
  PipelineResult result;
  if (const std::string why = parameters.check(); !why.empty())
  {
    result.error = "Invalid parameters: " + why;
    return result;
  }
  result.boundary = surface;
  const SurfaceReport report = CheckAndRepairSurface(result.boundary);
  if (!report.ok)
  {
    result.error = "Invalid boundary surface: " + report.message;
    return result;
  }
  result.warnings = report.warnings;
  result.boundarySource.resize(result.boundary.points.size());
  std::iota(result.boundarySource.begin(), result.boundarySource.end(), 0);
  if (parameters.remeshBoundary && !RemeshBoundary(result, density, surfaceDensity, parameters, visitor))
  {
    return result;
  }
  result.boundaryAngles = SummarizeTriangleAngles(result.boundary);
  const double start = parameters.remeshBoundary ? RemeshShare : 0.0;
  PartVisitor meshing(visitor, start, 1.0 - start);
  // The input triangles are kept exactly unless the boundary was remeshed:
  // only then may the improvement slide boundary vertices.
  MesherParameters stages = parameters;
  stages.improvement.boundaryVertexSliding = parameters.remeshBoundary && parameters.boundaryVertexSliding;
  // Remesher corners are input vertices, written back bit for bit: they
  // stay put (ImproveParameters::fixedVertices).
  for (std::size_t i = 0; parameters.remeshBoundary && i < result.boundarySource.size(); ++i)
  {
    if (result.boundarySource[i] >= 0)
    {
      stages.improvement.fixedVertices.push_back(static_cast<int>(i));
    }
  }
  GenerateMesh(result.boundary, density, stages, result.mesher, &meshing);
  if (!result.mesher.error.empty())
  {
    result.error = "Mesh generation failed: " + result.mesher.error;
  }
  return result;
}

} // namespace odt
