// SPDX-License-Identifier: BSD-3-Clause
#include "odtBoundaryOutput.h"

#include "odtBoundaryFaces.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace odt
{
namespace vtkadaptors
{

bool ReadBoundaryIds(vtkPolyData* input, const InputSurface& surface, const char* arrayName, std::vector<int>& ids,
  std::string& error)
{
  ids.clear();
  if (!arrayName || !*arrayName || std::strcmp(arrayName, "None") == 0)
  {
    return true;
  }
  vtkDataArray* array = input->GetCellData()->GetArray(arrayName);
  if (!array)
  {
    error = std::string("BoundaryIdArray: the input has no numeric cell array '") + arrayName + "'.";
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    std::ostringstream m;
    m << "BoundaryIdArray: the cell array '" << arrayName << "' has " << array->GetNumberOfComponents()
      << " components; boundary ids need one.";
    error = m.str();
    return false;
  }
  ids.reserve(surface.sourceCell.size());
  for (vtkIdType cell : surface.sourceCell)
  {
    const double v = cell >= 0 && cell < array->GetNumberOfTuples() ? array->GetTuple1(cell) : 1.0;
    if (!(v >= 1.0 && v <= VTK_INT_MAX) || v != std::floor(v))
    {
      std::ostringstream m;
      m << "BoundaryIdArray: the cell array '" << arrayName << "' has the value " << v << " on input cell " << cell
        << "; boundary ids must be whole numbers from 1 to " << VTK_INT_MAX
        << " (Gmsh, Abaqus and Exodus need positive ids).";
      error = m.str();
      ids.clear();
      return false;
    }
    ids.push_back(static_cast<int>(v));
  }
  return true;
}

std::vector<int> TransferBoundaryIds(const SurfaceMesh& original, const std::vector<int>& ids,
  const SurfaceMesh& remeshed)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : original.points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> triangles;
  for (const Triangle& t : original.triangles)
  {
    const vtkIdType v[3] = { t[0], t[1], t[2] };
    triangles->InsertNextCell(3, v);
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  std::vector<int> transferred;
  transferred.reserve(remeshed.triangles.size());
  for (const Triangle& t : remeshed.triangles)
  {
    const Vec3 c = (remeshed.points[t[0]] + remeshed.points[t[1]] + remeshed.points[t[2]]) / 3.0;
    double x[3] = { c[0], c[1], c[2] }, closest[3], distance2;
    vtkIdType cell = -1;
    int sub;
    locator->FindClosestPoint(x, closest, cell, sub, distance2);
    transferred.push_back(cell >= 0 && cell < static_cast<vtkIdType>(ids.size()) ? ids[cell] : 1);
  }
  return transferred;
}

vtkIdType BuildBoundaryOutput(const TetMesh& mesh, vtkPoints* meshPoints, const std::vector<Triangle>& boundaryTriangles,
  const std::vector<int>& triangleIds, const std::vector<vtkIdType>& inputPoint, vtkPointData* inputPointData,
  vtkPolyData* output)
{
  const std::vector<BoundaryFace> faces = ExtractBoundaryFaces(mesh.tets);
  const std::vector<int> match = MatchTriangles(faces, boundaryTriangles);

  // The boundary vertices come first in the volume output; keeping the
  // points up to the largest one used keeps their ids.
  int used = 0;
  for (const BoundaryFace& f : faces)
  {
    used = std::max({ used, f.vertices[0] + 1, f.vertices[1] + 1, f.vertices[2] + 1 });
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(used);
  for (vtkIdType i = 0; i < used; ++i)
  {
    points->SetPoint(i, meshPoints->GetPoint(i));
  }
  output->SetPoints(points);

  const vtkIdType nf = static_cast<vtkIdType>(faces.size());
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(nf, 3 * nf);
  vtkNew<vtkIntArray> boundaryId;
  boundaryId->SetName("BoundaryId");
  boundaryId->SetNumberOfTuples(nf);
  vtkNew<vtkIdTypeArray> tetId;
  tetId->SetName("TetId");
  tetId->SetNumberOfTuples(nf);
  vtkNew<vtkUnsignedCharArray> faceIndex;
  faceIndex->SetName("FaceIndex");
  faceIndex->SetNumberOfTuples(nf);
  vtkIdType unmatched = 0;
  for (vtkIdType i = 0; i < nf; ++i)
  {
    const BoundaryFace& f = faces[i];
    const vtkIdType v[3] = { f.vertices[0], f.vertices[1], f.vertices[2] };
    triangles->InsertNextCell(3, v);
    unmatched += match[i] < 0;
    boundaryId->SetValue(
      i, match[i] >= 0 && static_cast<std::size_t>(match[i]) < triangleIds.size() ? triangleIds[match[i]] : 1);
    tetId->SetValue(i, f.tet);
    faceIndex->SetValue(i, static_cast<unsigned char>(f.face));
  }
  output->SetPolys(triangles);
  output->GetCellData()->AddArray(boundaryId);
  output->GetCellData()->AddArray(tetId);
  output->GetCellData()->AddArray(faceIndex);
  output->GetCellData()->SetActiveScalars("BoundaryId");

  if (inputPointData && inputPointData->GetNumberOfArrays() > 0)
  {
    vtkPointData* pd = output->GetPointData();
    pd->CopyAllocate(inputPointData, used);
    for (vtkIdType v = 0; v < used; ++v)
    {
      const vtkIdType source = static_cast<std::size_t>(v) < inputPoint.size() ? inputPoint[v] : -1;
      if (source >= 0)
      {
        pd->CopyData(inputPointData, source, v);
      }
      else
      {
        pd->NullData(v);
      }
    }
  }
  return unmatched;
}

} // namespace vtkadaptors
} // namespace odt
