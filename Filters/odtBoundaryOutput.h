// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtBoundaryOutput.h
 * @brief Private to vtkODTMesher: its `Boundary` output (the boundary
 *        triangles of the mesh with their tags) and where the tags come from.
 *
 * FEM codes attach boundary conditions to tagged boundary faces. The tag of
 * a face, `BoundaryId`, is, in this order of preference:
 * 1. the value of an input cell array (BoundaryIdArray) on the input triangle
 *    the face is, or, with a remeshed boundary, on the input triangle closest
 *    to the face's centroid;
 * 2. with a remeshed boundary, the remesher's patch (the face between
 *    feature curves it lies on), numbered from 1;
 * 3. 1 everywhere.
 * Tags must be whole numbers from 1 to VTK_INT_MAX: Gmsh physical groups,
 * Abaqus surfaces and Exodus side sets need positive ids.
 */
#ifndef odtBoundaryOutput_h
#define odtBoundaryOutput_h

#include "odtTypes.h"
#include "odtVTKAdaptors.h"

#include "vtkType.h"

#include <string>
#include <vector>

class vtkPointData;
class vtkPoints;
class vtkPolyData;

namespace odt
{
namespace vtkadaptors
{

/**
 * The BoundaryId of each triangle of `surface` (as read by ReadSurface from
 * `input`) from the input cell array `arrayName`. Returns true with `ids`
 * empty when `arrayName` is null, empty or "None" (ParaView's "no array"
 * entry); false with `error` set when the array is missing, has more than one
 * component, or has a value on a triangle that is not a whole number from 1
 * to VTK_INT_MAX.
 */
bool ReadBoundaryIds(vtkPolyData* input, const InputSurface& surface, const char* arrayName, std::vector<int>& ids,
  std::string& error);

/**
 * `ids` (one per triangle of `original`) carried over to the triangles of
 * `remeshed`: each gets the id of the triangle of `original` closest to its
 * centroid. Both surfaces are in the same (normalised) coordinates.
 */
std::vector<int> TransferBoundaryIds(const SurfaceMesh& original, const std::vector<int>& ids,
  const SurfaceMesh& remeshed);

/**
 * Fills `output` with the boundary faces of `mesh`: triangles outward,
 * cell arrays `BoundaryId` (triangleIds[t] for the face that is triangle t
 * of `boundaryTriangles`, the surface the mesh was generated from; 1 if
 * `triangleIds` is empty), `TetId` (the tetrahedron of the volume output)
 * and `FaceIndex` (which of its faces, vtkTetra's numbering). The points are
 * the first points of `meshPoints` (the volume output's points), so a
 * boundary vertex has the same id in both outputs. The arrays of
 * `inputPointData` are copied to the vertices that are input points
 * (`inputPoint[v]` >= 0, one entry per boundary vertex); other vertices
 * (new vertices of a remeshed boundary) get 0. Returns the number of faces
 * that match no triangle of `boundaryTriangles` (0 unless the mesh is
 * broken); they get BoundaryId 1.
 */
vtkIdType BuildBoundaryOutput(const TetMesh& mesh, vtkPoints* meshPoints, const std::vector<Triangle>& boundaryTriangles,
  const std::vector<int>& triangleIds, const std::vector<vtkIdType>& inputPoint, vtkPointData* inputPointData,
  vtkPolyData* output);

} // namespace vtkadaptors
} // namespace odt

#endif
