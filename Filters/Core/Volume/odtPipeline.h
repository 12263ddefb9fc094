// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtPipeline.h
 * @brief From a closed input surface to a tetrahedral mesh: the data flow
 *        that the VTK mesher and odtmesh run, in one place.
 *
 *   surface → repair of a broken surface, SurfaceRepair Auto by default: a
 *             valid one is untouched (odtRepairSurface.h)
 *           → check and orientation repair (odtSurfaceCheck.h)
 *           → sizes: the interior count, or the one a target edge length
 *             needs, and a cap's density floor (odtSizeControl.h)
 *           → boundary remeshing, by default (odtSurfaceRemesher.h)
 *           → GenerateMesh: sampling, the optimiser's stages, the mesh
 *             stages (odtMesher.h, odtStages.h)
 *           → the mesh, its quality (odtQuality.h) and the boundary it has.
 * The caller adapts its inputs (normalised coordinates, density fields) and
 * writes the outputs; everything between is here.
 */
#ifndef odtPipeline_h
#define odtPipeline_h

#include "odtDensity.h"
#include "odtMesher.h"
#include "odtRepairSurface.h"
#include "odtShapeSizing.h"
#include "odtSizeControl.h"
#include "odtSurfaceRemesher.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include <string>
#include <vector>

namespace odt
{

struct PipelineResult
{
  /// Empty on success; otherwise why there is no mesh (one sentence).
  std::string error;
  /// Repairs of the input surface (orientation), one sentence each.
  std::vector<std::string> warnings;
  /// The run was aborted while the boundary was remeshed (or repaired):
  /// there is no mesh, and no error either.
  bool abortedWhileRemeshing = false;
  /// What the surface repair did (report.untouched: nothing).
  SurfaceRepairReport repair;
  /// The boundary the mesh has: the repaired input, or the remeshed surface.
  SurfaceMesh boundary;
  /// Per boundary vertex: the input vertex it is (every vertex when the
  /// boundary is kept; the corners when remeshed; those with an input
  /// vertex's coordinates when repaired), else -1.
  std::vector<int> boundarySource;
  bool boundaryRemeshed = false;
  /// The size asked for was too coarse for the part: the boundary was
  /// remeshed finer than asked (a warning says so).
  bool sizeTooCoarse = false;
  /// The wrapped boundary was wrapped again with alpha at the edge length
  /// (its remesh crossed itself at the first alpha; a warning says so).
  bool rewrapped = false;
  /// With the boundary remeshed: per boundary vertex, the vertex of the
  /// remesher's input it is (a corner, kept fixed), else -1.
  std::vector<int> remesherCorner;
  /// Triangle angles of `boundary`.
  TriangleAngleSummary boundaryAngles;
  /// With boundary remeshing: the remesher's report (angles before/after).
  SurfaceRemeshResult remeshing;
  /// The sizes used (odtSizeControl.h): the interior point count sampled,
  /// h₀ (0 when it could not be estimated), the cap's density floor.
  SizePlan sizes;
  /// The interior count asked (NumberOfInteriorPoints, or the one
  /// TargetEdgeLength gives before the shape is seen): sizes.
  /// numberOfInteriorPoints exceeds it where the shape needs more
  /// (odtShapeSizing.h: thin parts, a boundary refined beyond the size).
  int requestedInteriorPoints = 0;
  /// What the shape asked for.
  ShapeSizingReport shape;
  /// The mesher's result (mesh.points[i] for i < mesh.numberOfBoundaryPoints
  /// are boundary.points[i]).
  MesherResult mesher;
};

/**
 * Meshes the domain bounded by `surface` (normalised coordinates; any
 * orientation, checked and repaired here) with volume density `density`.
 * With parameters.remeshBoundary the surface is remeshed first, with surface
 * density `surfaceDensity` when given, else ρ^(4/5) of `density` (the
 * surface density that matches it); when the remesher fails, the input
 * triangles are kept (boundaryRemeshed false) with a warning saying why.
 * A surface the repair rebuilt by alpha wrapping is remeshed even without
 * remeshBoundary (it has none of the input's triangles to keep), with a
 * warning. `visitor` may be null. Never throws.
 */
PipelineResult MeshSurface(const SurfaceMesh& surface, const DensityField& density,
  const DensityField* surfaceDensity, const MesherParameters& parameters, Visitor* visitor = nullptr);

} // namespace odt

#endif
