// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtOptimizeMesh.h
 * @brief The mesh optimiser: an existing tetrahedral mesh (TetGen's, Gmsh's,
 *        a scanner pipeline's) improved by the mesher's own stages, with its
 *        boundary and its region interfaces kept exactly.
 *
 *   input tets → checks (orientation, manifold faces and boundary,
 *                coincident points) → the constraints: the boundary faces
 *                (used by one tet) and the interfaces (interior faces between
 *                tets of different regions), and their vertices, locked
 *              → GenerateMeshFrom (odtMesher.h): the driver's stages from the
 *                input's interior vertices instead of sampled ones: the first
 *                triangulation is TetGen's constrained Delaunay
 *                tetrahedralisation of all the input's points with those
 *                faces as constraints, the incremental triangulator follows
 *                the optimiser's moves (L-BFGS, or global ODT), then sliver
 *                perturbation and the improvement stage, as in the mesher.
 *
 * Why the constraints are what they are: the boundary faces are what a user
 * sees of the mesh and what boundary conditions are attached to; the
 * interfaces carry material regions. Both are kept bit for bit: their
 * vertices are never moved, their triangles are constraining faces of every
 * triangulation (TetGen's -p facets, the persistent mesh's constrained
 * faces), so no flip, relocation or improvement operation removes them, and
 * the boundary guard keeps free vertices from crossing them (each free
 * vertex stays in its region).
 *
 * An interior vertex closer to a constraining triangle than the boundary
 * guard's clearance (1% of the mean constraint edge) is locked too: TetGen
 * refuses free points that close (odtTriangulator.h), and the optimiser
 * would not move it farther in any case. Points that no tet uses are left
 * out (reported in MeshOptimizerResult::unusedPoints).
 *
 * All coordinates are normalised (odt::Normalisation); the caller maps back.
 */
#ifndef odtOptimizeMesh_h
#define odtOptimizeMesh_h

#include "odtDensity.h"
#include "odtMesher.h"
#include "odtParameters.h"
#include "odtQuality.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include <string>
#include <vector>

namespace odt
{

/**
 * The optimiser's parameters: the mesher's stage parameters (the same
 * names, defaults and ranges), of which the sampling and boundary ones are
 * not used.
 */
struct MeshOptimizerParameters
{
  /// The driver's parameters, with their defaults. numberOfInteriorPoints,
  /// remeshBoundary, numberOfSurfacePoints, featureAngle and
  /// boundaryVertexSliding are not used (the points are the input's, the
  /// boundary is kept exactly).
  MesherParameters stages;

  /// Empty when usable, else the reason (MeshOptimizerParameterTable's
  /// ranges, then the mesher's own checks).
  std::string check() const;
};

/// The user-visible parameters of MeshOptimizerParameters: the entries of
/// MesherParameterTable that the optimiser uses (MakeNested).
const ParameterTable<MeshOptimizerParameters>& MeshOptimizerParameterTable();

/// The mesh to optimise.
struct MeshOptimizerInput
{
  std::vector<Vec3> points; ///< normalised coordinates
  /// Positively oriented (TetOrientation > 0, VTK's convention).
  std::vector<Tetrahedron> tets;
  /// Per tet, its region (any integers), or empty for one region.
  std::vector<int> regions;
};

struct MeshOptimizerResult
{
  /// Empty on success; otherwise why there is no mesh (one sentence).
  std::string error;
  /// The driver's result. mesh.points[i] for i < mesh.numberOfBoundaryPoints
  /// are the locked input vertices, unmoved, in input order; the rest are
  /// free (moved, inserted by the improvement, or Steiner points).
  MesherResult mesher;
  /// Per output vertex: the input vertex it is when it sits exactly where
  /// that vertex was (every locked vertex; free ones that did not move),
  /// else -1.
  std::vector<int> source;
  /// The constraints: the locked points and the triangles (boundary faces,
  /// then interface faces) on their indices.
  SurfaceMesh constraints;
  int boundaryFaces = 0;
  int interfaceFaces = 0;
  /// Interior vertices locked because they were too close to a constraint.
  int lockedInteriorVertices = 0;
  /// Input points used by no tetrahedron (left out of the output).
  int unusedPoints = 0;
  /// The input's quality (sliver bound: the parameters').
  QualitySummary input;
  double inputVolume = 0.0;
};

/**
 * Optimises `input` (see the file comment) with ρ = `density`. Never
 * throws. Bad input (no tetrahedra, non-finite coordinates, inverted or flat
 * tetrahedra, a face of more than two tetrahedra, a non-manifold boundary,
 * coincident points, overlapping tetrahedra) gives `error` and no mesh.
 * `visitor` may be null.
 */
MeshOptimizerResult OptimizeMesh(const MeshOptimizerInput& input, const DensityField& density,
  const MeshOptimizerParameters& parameters, Visitor* visitor = nullptr);

} // namespace odt

#endif
